#include "render/avatar_drawable.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <QImage>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <QOpenGLTexture>
#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>

#include "render/camera.h"
#include "render/occlusion_bake.h"
#include "render/shaders.h"
#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/model/colour_grade.h"

namespace avatara::render {

namespace {

// Painted regions tint their vertices with the paint's colour, blended by the region weight,
// so edges are as soft as the region's falloff and independent of the mesh's resolution.
std::vector<glm::vec4> vertexPaint(const model::Avatar& avatar, const model::MeshInstance& mesh,
                                   const std::vector<std::string>& perPixel) {
  std::vector<glm::vec4> paint(mesh.mesh.vertexCount(), glm::vec4(0.0f));
  for (const model::Part& part : avatar.parts) {
    for (const std::string& regionId : part.render.paintedRegions) {
      const model::Region* region = avatar.findRegion(regionId);
      const model::Material* material = region ? avatar.findMaterial(region->material) : nullptr;
      if (!material || region->mesh != mesh.id) continue;
      if (std::find(perPixel.begin(), perPixel.end(), region->id) != perPixel.end()) continue;
      for (std::size_t i = 0; i < region->vertices.size(); ++i) {
        glm::vec4& p = paint[region->vertices[i]];
        const float w = region->weights[i];
        p = glm::vec4(glm::mix(glm::vec3(p), material->diffuse, w), std::max(p.a, w));
      }
    }
  }
  return paint;
}

}  // namespace

AvatarDrawable::AvatarDrawable() = default;
AvatarDrawable::~AvatarDrawable() = default;

Status AvatarDrawable::create(QOpenGLFunctions_3_3_Core& gl, const model::Avatar& avatar) {
  release();
  gl_ = &gl;
  // One GPU mesh per avatar mesh, in the order frames list them.
  for (std::size_t i = 0; const model::MeshInstance* mesh = avatar.meshAt(i); ++i) {
    meshes_.emplace_back();
    AVATARA_CHECK(createMesh(avatar, *mesh, meshes_.back()));
  }
  bakeOcclusion(avatar);
  return success();
}

Result<QOpenGLShaderProgram*> AvatarDrawable::programFor(const GpuMesh& mesh, MaterialGroup& group) {
  QOpenGLShaderProgram*& cached = group.programs[mesh.vertexPaint ? 1 : 0];
  if (cached) return cached;
  const shaders::FragmentVariant variant{group.texture != nullptr, group.cutout, mesh.vertexPaint};
  auto& program = programs_[{variant, mesh.paintCode}];
  if (program) return cached = program.get();
  auto made = std::make_unique<QOpenGLShaderProgram>();
  if (!made->addShaderFromSourceCode(QOpenGLShader::Vertex, shaders::kAvatarVertex) ||
      !made->addShaderFromSourceCode(QOpenGLShader::Fragment,
                                     QString::fromStdString(shaders::avatarFragment(variant, mesh.paintCode))) ||
      !made->link()) {
    std::string log = made->log().toStdString();
    programs_.erase({variant, mesh.paintCode});
    return Error{"cannot build the avatar shader: " + log};
  }
  program = std::move(made);
  return cached = program.get();
}

Status AvatarDrawable::createMesh(const model::Avatar& avatar, const model::MeshInstance& instance, GpuMesh& gpu) {
  const geometry::Mesh& mesh = instance.mesh;

  // Wedges: one per distinct (vertex, uv) pair among the triangle corners.
  std::map<std::pair<std::uint32_t, std::pair<float, float>>, std::uint32_t> wedgeOf;
  std::vector<glm::vec2> wedgeUv;
  std::vector<std::uint32_t> cornerWedge(3 * mesh.triangleCount());
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = mesh.triangles[t][c];
      const glm::vec2 uv = mesh.hasUvs() ? mesh.cornerUvs[3 * t + c] : glm::vec2(0.0f);
      auto [it, inserted] = wedgeOf.try_emplace({v, {uv.x, uv.y}}, static_cast<std::uint32_t>(gpu.wedgeVertex.size()));
      if (inserted) {
        gpu.wedgeVertex.push_back(v);
        wedgeUv.push_back(uv);
      }
      cornerWedge[3 * t + c] = it->second;
    }
  }

  // One material per mesh, one draw call.
  const std::vector<std::uint32_t>& indices = cornerWedge;
  {
    const model::Material* m = avatar.findMaterial(instance.material);
    MaterialGroup group;
    group.material = m;
    group.firstIndex = 0;
    group.indexCount = static_cast<std::uint32_t>(indices.size());
    if (m && !m->diffuseMap.empty()) {
      std::string problem;
      const Texture* texture = textureFor(*m, problem);
      if (!texture)
        return errorAt(instance.source.string(), "texture '" + m->diffuseMap.name + "' of material '" + m->id + "': " + problem);
      group.texture = texture->texture.get();
      group.cutout = texture->cutout;
    }
    gpu.groups.push_back(group);
  }

  auto& gl = *gl_;
  gl.glGenVertexArrays(1, &gpu.vao);
  gl.glBindVertexArray(gpu.vao);
  const auto wedgeBytes = static_cast<GLsizeiptr>(gpu.wedgeVertex.size() * sizeof(glm::vec3));
  auto makeBuffer = [&](unsigned& buffer, GLuint location, int components, GLsizeiptr bytes, const void* data, GLenum usage) {
    gl.glGenBuffers(1, &buffer);
    gl.glBindBuffer(GL_ARRAY_BUFFER, buffer);
    gl.glBufferData(GL_ARRAY_BUFFER, bytes, data, usage);
    gl.glEnableVertexAttribArray(location);
    gl.glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
  };
  // The rest pose goes in first: the occlusion bake draws it.
  std::vector<glm::vec3> wedgePositions(gpu.wedgeVertex.size()), wedgeNormals(gpu.wedgeVertex.size());
  for (std::size_t w = 0; w < gpu.wedgeVertex.size(); ++w) {
    wedgePositions[w] = mesh.positions[gpu.wedgeVertex[w]];
    wedgeNormals[w] = mesh.normals[gpu.wedgeVertex[w]];
  }
  makeBuffer(gpu.positionBuffer, 0, 3, wedgeBytes, wedgePositions.data(), GL_STREAM_DRAW);
  makeBuffer(gpu.normalBuffer, 1, 3, wedgeBytes, wedgeNormals.data(), GL_STREAM_DRAW);
  makeBuffer(gpu.uvBuffer, 2, 2, static_cast<GLsizeiptr>(wedgeUv.size() * sizeof(glm::vec2)), wedgeUv.data(), GL_STATIC_DRAW);
  const std::vector<float> open(gpu.wedgeVertex.size(), 1.0f);
  makeBuffer(gpu.exposureBuffer, 3, 1, static_cast<GLsizeiptr>(open.size() * sizeof(float)), open.data(), GL_STATIC_DRAW);
  makeBuffer(gpu.restBuffer, 5, 3, wedgeBytes, wedgePositions.data(), GL_STATIC_DRAW);
  makeBuffer(gpu.restNormalBuffer, 6, 3, wedgeBytes, wedgeNormals.data(), GL_STATIC_DRAW);
  gpu.pixelPaint = fragmentPaint(avatar, instance);
  gpu.paintCode = paintShader(gpu.pixelPaint);
  gpu.regionPaint = vertexPaint(avatar, instance, gpu.pixelPaint.regionIds);
  gpu.vertexPaint = std::any_of(gpu.regionPaint.begin(), gpu.regionPaint.end(), [](const glm::vec4& p) { return p.a > 0.0f; });
  std::vector<glm::vec4> wedgePaint(gpu.wedgeVertex.size());
  for (std::size_t w = 0; w < gpu.wedgeVertex.size(); ++w) wedgePaint[w] = gpu.regionPaint[gpu.wedgeVertex[w]];
  makeBuffer(gpu.paintBuffer, 4, 4, static_cast<GLsizeiptr>(wedgePaint.size() * sizeof(glm::vec4)), wedgePaint.data(), GL_STATIC_DRAW);
  gl.glGenBuffers(1, &gpu.indexBuffer);
  gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indexBuffer);
  gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                  indices.data(), GL_STATIC_DRAW);
  gl.glBindVertexArray(0);
  gpu.staging.resize(gpu.wedgeVertex.size());
  return success();
}

void AvatarDrawable::bakeOcclusion(const model::Avatar& avatar) {
  // The head, where cavities matter, at the bake's full resolution; the avatar's "head" region
  // says where it is, else the whole avatar is baked.
  geometry::Aabb focus;
  if (const model::Region* head = avatar.findRegion("head"))
    if (const model::MeshInstance* mesh = avatar.findMesh(head->mesh))
      for (std::uint32_t v : head->vertices) focus.extend(mesh->mesh.positions[v]);
  if (focus.empty()) focus = avatar.bounds();

  std::vector<OcclusionMesh> meshes;
  for (std::size_t i = 0; i < meshes_.size(); ++i) {
    const model::MeshInstance& instance = *avatar.meshAt(i);
    OcclusionMesh mesh{&instance.mesh.positions, &instance.mesh.normals, meshes_[i].vao, {}};
    for (const MaterialGroup& group : meshes_[i].groups)
      mesh.ranges.push_back({group.firstIndex, group.indexCount, group.texture ? group.texture->textureId() : 0u});
    meshes.push_back(std::move(mesh));
  }
  const auto exposure = bakeExposure(*gl_, meshes, focus);
  for (std::size_t i = 0; i < meshes_.size(); ++i) {
    GpuMesh& gpu = meshes_[i];
    std::vector<float> wedgeExposure(gpu.wedgeVertex.size());
    for (std::size_t w = 0; w < gpu.wedgeVertex.size(); ++w) wedgeExposure[w] = exposure[i][gpu.wedgeVertex[w]];
    gl_->glBindBuffer(GL_ARRAY_BUFFER, gpu.exposureBuffer);
    gl_->glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(wedgeExposure.size() * sizeof(float)), wedgeExposure.data());
  }
  gl_->glBindBuffer(GL_ARRAY_BUFFER, 0);
}

const AvatarDrawable::Texture* AvatarDrawable::textureFor(const model::Material& material, std::string& problem) {
  for (const Texture& texture : textures_)
    if (texture.material == &material) return &texture;
  QImage image;
  const model::TextureImage& source = material.diffuseMap;
  if (!source.encoded.empty()) {
    image.loadFromData(source.encoded.data(), static_cast<int>(source.encoded.size()));
  } else {
    // Read as every file is (a package's texture is an entry of the package, not a file).
    auto bytes = readFileBounded(source.file, limits::kMaxTextureBytes, "a texture");
    if (!bytes) {
      problem = bytes.error().message;
      return nullptr;
    }
    image.loadFromData(reinterpret_cast<const uchar*>(bytes->data()), static_cast<int>(bytes->size()));
  }
  if (image.isNull()) {
    problem = "cannot decode the image";
    return nullptr;
  }
  const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888).mirrored();
  // Stored as sRGB, so that the shader samples linear light without converting each texel.
  Texture texture{&material, std::make_unique<QOpenGLTexture>(QOpenGLTexture::Target2D), false};
  texture.texture->setFormat(QOpenGLTexture::SRGB8_Alpha8);
  texture.texture->setSize(rgba.width(), rgba.height());
  texture.texture->setMipLevels(texture.texture->maximumMipLevels());
  texture.texture->allocateStorage(QOpenGLTexture::RGBA, QOpenGLTexture::UInt8);
  texture.texture->setData(QOpenGLTexture::RGBA, QOpenGLTexture::UInt8, rgba.constBits());
  texture.texture->generateMipMaps();
  texture.texture->setMinificationFilter(QOpenGLTexture::LinearMipMapLinear);
  texture.texture->setMagnificationFilter(QOpenGLTexture::Linear);
  texture.texture->setWrapMode(QOpenGLTexture::Repeat);
  for (int y = 0; y < rgba.height() && !texture.cutout; ++y) {
    const uchar* row = rgba.constScanLine(y);
    for (int x = 0; x < rgba.width() && !texture.cutout; ++x) texture.cutout = row[4 * x + 3] < 128;
  }
  textures_.push_back(std::move(texture));
  return &textures_.back();
}

void AvatarDrawable::update(const model::AvatarFrame& frame) {
  if (!gl_) return;
  auto& gl = *gl_;
  bounds_ = {};
  for (std::size_t i = 0; i < meshes_.size() && i < frame.meshes.size(); ++i) {
    GpuMesh& gpu = meshes_[i];
    const auto bytes = static_cast<GLsizeiptr>(gpu.staging.size() * sizeof(glm::vec3));
    const model::MeshFrame& m = frame.meshes[i];
    for (std::size_t w = 0; w < gpu.wedgeVertex.size(); ++w) gpu.staging[w] = m.positions[gpu.wedgeVertex[w]];
    for (const glm::vec3& p : gpu.staging) bounds_.extend(p);
    gl.glBindBuffer(GL_ARRAY_BUFFER, gpu.positionBuffer);
    gl.glBufferData(GL_ARRAY_BUFFER, bytes, gpu.staging.data(), GL_STREAM_DRAW);
    for (std::size_t w = 0; w < gpu.wedgeVertex.size(); ++w) gpu.staging[w] = m.normals[gpu.wedgeVertex[w]];
    gl.glBindBuffer(GL_ARRAY_BUFFER, gpu.normalBuffer);
    gl.glBufferData(GL_ARRAY_BUFFER, bytes, gpu.staging.data(), GL_STREAM_DRAW);
  }
  gl.glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void AvatarDrawable::setOverlay(std::size_t mesh, std::span<const glm::vec4> colours) {
  if (mesh >= meshes_.size()) return;
  GpuMesh& gpu = meshes_[mesh];
  const bool clear = colours.size() != gpu.regionPaint.size();
  std::vector<glm::vec4> wedgePaint(gpu.wedgeVertex.size());
  gpu.vertexPaint = false;
  for (std::size_t w = 0; w < gpu.wedgeVertex.size(); ++w) {
    const std::uint32_t v = gpu.wedgeVertex[w];
    const glm::vec4 under = gpu.regionPaint[v];
    if (clear || colours[v].a <= 0.0f) {
      wedgePaint[w] = under;
    } else {
      const glm::vec4 over = colours[v];
      wedgePaint[w] = glm::vec4(glm::mix(glm::vec3(under), glm::vec3(over), over.a / std::max(over.a, under.a)),
                                std::max(over.a, under.a));
    }
    gpu.vertexPaint = gpu.vertexPaint || wedgePaint[w].a > 0.0f;
  }
  gl_->glBindBuffer(GL_ARRAY_BUFFER, gpu.paintBuffer);
  gl_->glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(wedgePaint.size() * sizeof(glm::vec4)), wedgePaint.data());
  gl_->glBindBuffer(GL_ARRAY_BUFFER, 0);
}

Status AvatarDrawable::drawWireframe(const Camera& camera, float aspect, const glm::vec4& colour) {
  auto& gl = *gl_;
  // Lines drawn a little toward the viewer, so that they win the depth test against the
  // surface they lie on and lose it against surfaces in front.
  gl.glEnable(GL_POLYGON_OFFSET_LINE);
  gl.glPolygonOffset(-1.0f, -1.0f);
  gl.glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  // Blended by the colour's alpha over the surface; the picture itself stays opaque.
  gl.glEnable(GL_BLEND);
  gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  const Status drawn = drawWith(camera, aspect, colour);
  gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.glDisable(GL_BLEND);
  gl.glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.glDisable(GL_POLYGON_OFFSET_LINE);
  return drawn;
}

Status AvatarDrawable::draw(const Camera& camera, float aspect) { return drawWith(camera, aspect, glm::vec4(0.0f)); }

void AvatarDrawable::setCamera(QOpenGLShaderProgram& program, const Camera& camera, float aspect, const glm::vec4& flat) {
  auto& gl = *gl_;
  program.bind();
  gl.glUniform4fv(program.uniformLocation("uFlat"), 1, glm::value_ptr(flat));
  const glm::mat4 view = camera.view();
  const glm::mat4 projection = camera.projection(aspect);
  gl.glUniformMatrix4fv(program.uniformLocation("uView"), 1, GL_FALSE, glm::value_ptr(view));
  gl.glUniformMatrix4fv(program.uniformLocation("uProjection"), 1, GL_FALSE, glm::value_ptr(projection));
  program.setUniformValue("uTexture", 0);
}

Status AvatarDrawable::drawWith(const Camera& camera, float aspect, const glm::vec4& flat) {
  auto& gl = *gl_;
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDisable(GL_CULL_FACE);  // MakeHuman-style meshes are seen from inside at the lips
  // Opaque materials first, so that the cutouts behind them fail the depth test.
  std::vector<QOpenGLShaderProgram*> prepared;  // programs given this draw's camera
  QOpenGLShaderProgram* bound = nullptr;
  for (const bool cutout : {false, true}) {
    for (GpuMesh& gpu : meshes_) {
      for (MaterialGroup& group : gpu.groups) {
        if (group.cutout != cutout) continue;
        auto made = programFor(gpu, group);
        if (!made) {
          if (bound) bound->release();
          gl.glBindVertexArray(0);
          return made.error();
        }
        QOpenGLShaderProgram& program = **made;
        if (bound != &program) {
          if (std::find(prepared.begin(), prepared.end(), &program) == prepared.end()) {
            setCamera(program, camera, aspect, flat);
            prepared.push_back(&program);
          } else {
            program.bind();
          }
          bound = &program;
        }
        gl.glBindVertexArray(gpu.vao);
        const model::Material fallback;
        const model::Material& m = group.material ? *group.material : fallback;
        const glm::vec3 albedo = glm::pow(glm::clamp(m.diffuse, 0.0f, 1.0f), glm::vec3(2.2f));
        gl.glUniform3fv(program.uniformLocation("uAlbedo"), 1, glm::value_ptr(albedo));
        gl.glUniform3fv(program.uniformLocation("uSpecular"), 1, glm::value_ptr(m.specular));
        program.setUniformValue("uShininess", m.shininess);
        program.setUniformValue("uWrap", m.wrap);
        program.setUniformValue("uOcclusion", m.occlusion);
        const glm::mat3 grade = model::colourGrade(m.hue, m.saturation);
        gl.glUniformMatrix3fv(program.uniformLocation("uGrade"), 1, GL_FALSE, glm::value_ptr(grade));
        if (group.texture) group.texture->bind(0);
        gl.glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(group.indexCount), GL_UNSIGNED_INT,
                          reinterpret_cast<const void*>(static_cast<std::uintptr_t>(group.firstIndex) * sizeof(std::uint32_t)));
        if (group.texture) group.texture->release(0);
      }
    }
  }
  if (bound) bound->release();
  gl.glBindVertexArray(0);
  return success();
}

void AvatarDrawable::release() {
  bounds_ = {};
  if (gl_) {
    for (GpuMesh& gpu : meshes_) {
      gl_->glDeleteVertexArrays(1, &gpu.vao);
      unsigned buffers[] = {gpu.positionBuffer, gpu.normalBuffer, gpu.uvBuffer, gpu.exposureBuffer,
                            gpu.paintBuffer, gpu.restBuffer, gpu.restNormalBuffer, gpu.indexBuffer};
      gl_->glDeleteBuffers(GLsizei(std::size(buffers)), buffers);
    }
  }
  meshes_.clear();
  textures_.clear();
  programs_.clear();
}

}  // namespace avatara::render
