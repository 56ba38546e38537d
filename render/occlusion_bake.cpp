#include "render/occlusion_bake.h"

#include "runtime/core/angles.h"

#include <cmath>

#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace avatara::render {

namespace {

const char* const kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 2) in vec2 aUv;
uniform mat4 uMatrix;
out vec2 vUv;
void main() { vUv = aUv; gl_Position = uMatrix * vec4(aPosition, 1.0); }
)";
const char* const kDepthFragment = R"(#version 330 core
in vec2 vUv;
uniform bool uHasTexture;
uniform sampler2D uTexture;
void main() { if (uHasTexture && texture(uTexture, vUv).a < 0.5) discard; }
)";

// Directions spread evenly over the sphere (a Fibonacci spiral).
std::vector<glm::vec3> sphereDirections(int n) {
  std::vector<glm::vec3> out;
  const float golden = kPiF * (3.0f - std::sqrt(5.0f));
  for (int i = 0; i < n; ++i) {
    const float y = 1.0f - 2.0f * (float(i) + 0.5f) / float(n);
    const float r = std::sqrt(std::max(0.0f, 1.0f - y * y));
    out.emplace_back(std::cos(golden * float(i)) * r, y, std::sin(golden * float(i)) * r);
  }
  return out;
}

}  // namespace

std::vector<std::vector<float>> bakeExposure(QOpenGLFunctions_3_3_Core& gl, const std::vector<OcclusionMesh>& meshes,
                                             const geometry::Aabb& focus, const OcclusionOptions& options) {
  std::vector<std::vector<float>> exposure(meshes.size());
  std::vector<std::vector<float>> seen(meshes.size()), total(meshes.size());
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    exposure[m].assign(meshes[m].positions->size(), 1.0f);
    seen[m].assign(meshes[m].positions->size(), 0.0f);
    total[m].assign(meshes[m].positions->size(), 0.0f);
  }
  if (focus.empty()) return exposure;

  QOpenGLShaderProgram program;
  if (!program.addShaderFromSourceCode(QOpenGLShader::Vertex, kDepthVertex) ||
      !program.addShaderFromSourceCode(QOpenGLShader::Fragment, kDepthFragment) || !program.link())
    return exposure;  // no bake: shading falls back to unoccluded

  const int res = options.resolution;
  GLuint fbo = 0, depth = 0;
  gl.glGenFramebuffers(1, &fbo);
  gl.glGenTextures(1, &depth);
  gl.glBindTexture(GL_TEXTURE_2D, depth);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, res, res, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
  gl.glDrawBuffer(GL_NONE);
  gl.glReadBuffer(GL_NONE);
  const bool complete = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;

  const glm::vec3 center = focus.center();
  const float radius = 0.5f * glm::length(focus.size());
  // Occluders come from the whole scene in front of the focus box, so the eye stands well off.
  const float standOff = 4.0f * radius + 1.0f;
  const float nearPlane = 0.01f, farPlane = standOff + 2.0f * radius;
  const float texel = 2.0f * radius / float(res);
  const float depthBias = 1.5f * texel / (farPlane - nearPlane);
  std::vector<float> buffer(static_cast<std::size_t>(res) * res);

  gl.glEnable(GL_DEPTH_TEST);
  gl.glDisable(GL_CULL_FACE);
  gl.glViewport(0, 0, res, res);
  program.bind();
  program.setUniformValue("uTexture", 0);
  for (const glm::vec3& d : sphereDirections(options.directions)) {
    if (!complete) break;
    const glm::vec3 up = std::abs(d.y) > 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::mat4 matrix = glm::ortho(-radius, radius, -radius, radius, nearPlane, farPlane) *
                             glm::lookAt(center + d * standOff, center, up);
    gl.glUniformMatrix4fv(program.uniformLocation("uMatrix"), 1, GL_FALSE, glm::value_ptr(matrix));
    gl.glClear(GL_DEPTH_BUFFER_BIT);
    for (const OcclusionMesh& mesh : meshes) {
      gl.glBindVertexArray(mesh.vao);
      for (const OcclusionRange& range : mesh.ranges) {
        program.setUniformValue("uHasTexture", range.texture != 0);
        gl.glActiveTexture(GL_TEXTURE0);
        gl.glBindTexture(GL_TEXTURE_2D, range.texture);
        gl.glDrawElements(GL_TRIANGLES, GLsizei(range.indexCount), GL_UNSIGNED_INT,
                          reinterpret_cast<const void*>(std::uintptr_t(range.firstIndex) * sizeof(std::uint32_t)));
      }
    }
    gl.glBindTexture(GL_TEXTURE_2D, 0);
    gl.glBindVertexArray(0);
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.glReadPixels(0, 0, res, res, GL_DEPTH_COMPONENT, GL_FLOAT, buffer.data());

    for (std::size_t m = 0; m < meshes.size(); ++m) {
      const auto& positions = *meshes[m].positions;
      const auto& normals = *meshes[m].normals;
      for (std::size_t v = 0; v < positions.size(); ++v) {
        const glm::vec3& p = positions[v];
        if (p.x < focus.min.x || p.y < focus.min.y || p.z < focus.min.z || p.x > focus.max.x || p.y > focus.max.y ||
            p.z > focus.max.z)
          continue;
        // Only the hemisphere a vertex faces lights it; weight by the cosine. The test point sits
        // a texel off the surface so that the surface does not shadow itself.
        const float w = glm::dot(normals[v], d);
        if (w <= 0.0f) continue;
        total[m][v] += w;
        const glm::vec4 clip = matrix * glm::vec4(p + normals[v] * texel, 1.0f);
        const int x = int((clip.x * 0.5f + 0.5f) * float(res));
        const int y = int((clip.y * 0.5f + 0.5f) * float(res));
        if (x < 0 || y < 0 || x >= res || y >= res) continue;
        const float z = clip.z * 0.5f + 0.5f;
        if (z <= buffer[static_cast<std::size_t>(y) * res + x] + depthBias) seen[m][v] += w;
      }
    }
  }
  program.release();
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.glDeleteFramebuffers(1, &fbo);
  gl.glDeleteTextures(1, &depth);

  for (std::size_t m = 0; m < meshes.size(); ++m)
    for (std::size_t v = 0; v < exposure[m].size(); ++v)
      if (total[m][v] > 0.0f) exposure[m][v] = seen[m][v] / total[m][v];
  return exposure;
}

}  // namespace avatara::render
