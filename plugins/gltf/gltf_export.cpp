#include "plugins/gltf/gltf_export.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "plugins/gltf/humanoid_skeleton.h"
#include "plugins/gltf/joint_tracks.h"
#include "plugins/gltf/occlusion.h"
#include "plugins/gltf/srgb.h"
#include "plugins/gltf/texture_bake.h"
#include "plugins/gltf/vrm_extension.h"
#include "runtime/body/rig.h"
#include "runtime/core/atomic_file.h"
#include "runtime/core/build_config.h"
#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/player/avatar_evaluator.h"

namespace avatara::gltf {

namespace {

constexpr int kArrayBuffer = TINYGLTF_TARGET_ARRAY_BUFFER;
constexpr int kElementArrayBuffer = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;

// The Blinn–Phong lobe as a GGX roughness: the usual match of their widths, made rougher as the
// specular colour is weaker (glTF's dielectric reflects 4 % at normal incidence whatever the
// material, so a faint Phong highlight needs a broad lobe to stay faint).
double roughness(const model::Material& m) {
  const double width = std::sqrt(2.0 / (double(m.shininess) + 2.0));
  const double strength = std::clamp(double(glm::dot(m.specular, glm::vec3(0.2126f, 0.7152f, 0.0722f))), 0.0, 1.0);
  return std::clamp(width + (1.0 - width) * (1.0 - strength) * 0.6, 0.05, 1.0);
}

// The size of a baked paint texture: fine enough for an eyebrow's 7 mm on a head that takes a
// fraction of the body's texture space.
constexpr int kPaintTextureSize = 2048;

// One buffer, its views 4-byte aligned, accessors over them.
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& model) : model_(model) {
    model_.buffers.emplace_back();
  }

  int view(const void* data, std::size_t bytes, int target) {
    auto& buffer = model_.buffers[0].data;
    while (buffer.size() % 4) buffer.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* bytesIn = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), bytesIn, bytesIn + bytes);
    model_.bufferViews.push_back(view);
    return int(model_.bufferViews.size() - 1);
  }

  int accessor(int view, int componentType, int type, std::size_t count, std::string name = {}) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.byteOffset = 0;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    a.name = std::move(name);
    model_.accessors.push_back(std::move(a));
    return int(model_.accessors.size() - 1);
  }

  int vec3s(const std::vector<glm::vec3>& values, bool bounds, std::string name = {}) {
    const int v = view(values.data(), values.size() * sizeof(glm::vec3), kArrayBuffer);
    const int a = accessor(v, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, values.size(), std::move(name));
    if (bounds) setBounds(a, values, false);
    return a;
  }

  // A morph target's deltas: sparse when listing the moved vertices costs less than all of them.
  int deltas(std::size_t vertexCount, const std::vector<std::uint32_t>& indices, const std::vector<glm::vec3>& values,
             bool bounds, std::string name) {
    const std::size_t sparseBytes = indices.size() * (sizeof(std::uint32_t) + sizeof(glm::vec3));
    if (!indices.empty() && sparseBytes >= vertexCount * sizeof(glm::vec3)) {
      std::vector<glm::vec3> dense(vertexCount, glm::vec3(0.0f));
      for (std::size_t i = 0; i < indices.size(); ++i) dense[indices[i]] = values[i];
      return vec3s(dense, bounds, std::move(name));
    }
    // A target that moves nothing here still needs one entry: a sparse accessor lists at least one.
    static const std::vector<std::uint32_t> kFirstVertex = {0};
    static const std::vector<glm::vec3> kNoMove = {glm::vec3(0.0f)};
    const std::vector<std::uint32_t>& sparseIndices = indices.empty() ? kFirstVertex : indices;
    const std::vector<glm::vec3>& sparseValues = indices.empty() ? kNoMove : values;
    const int indexView = view(sparseIndices.data(), sparseIndices.size() * sizeof(std::uint32_t), 0);
    const int valueView = view(sparseValues.data(), sparseValues.size() * sizeof(glm::vec3), 0);
    tinygltf::Accessor a;
    a.bufferView = -1;
    a.byteOffset = 0;
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = vertexCount;
    a.name = std::move(name);
    a.sparse.isSparse = true;
    a.sparse.count = int(sparseIndices.size());
    a.sparse.indices.bufferView = indexView;
    a.sparse.indices.byteOffset = 0;
    a.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.sparse.values.bufferView = valueView;
    a.sparse.values.byteOffset = 0;
    model_.accessors.push_back(std::move(a));
    const int index = int(model_.accessors.size() - 1);
    // The bounds of the whole array: the listed values and, where vertices are left out, zero.
    if (bounds) setBounds(index, sparseValues, sparseIndices.size() < vertexCount);
    return index;
  }

 private:
  void setBounds(int accessor, const std::vector<glm::vec3>& values, bool includeZero) {
    glm::vec3 lo(includeZero ? 0.0f : INFINITY), hi(includeZero ? 0.0f : -INFINITY);
    for (const glm::vec3& v : values) lo = glm::min(lo, v), hi = glm::max(hi, v);
    if (values.empty()) lo = hi = glm::vec3(0.0f);
    model_.accessors[std::size_t(accessor)].minValues = {lo.x, lo.y, lo.z};
    model_.accessors[std::size_t(accessor)].maxValues = {hi.x, hi.y, hi.z};
  }
  tinygltf::Model& model_;
};

// The triangles of one frame mesh that go into one glTF mesh, and the glTF vertices they make:
// one per distinct (vertex, texture coordinate) pair, since glTF has no per-corner attributes.
struct Piece {
  std::string name;
  std::size_t frameMesh = 0;
  std::vector<std::size_t> triangles{};
  bool morphs = false;
  std::vector<std::uint32_t> source{};     // glTF vertex → frame mesh vertex
  std::vector<glm::vec2> uvs{};            // per glTF vertex, if the mesh has them
  std::vector<std::uint32_t> indices{};    // 3 per triangle, into the glTF vertices
};

void buildVertices(const geometry::Mesh& mesh, Piece& piece) {
  std::map<std::pair<std::uint32_t, std::pair<float, float>>, std::uint32_t> made;
  const bool uvs = mesh.hasUvs();
  for (std::size_t t : piece.triangles)
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = mesh.triangles[t][std::size_t(c)];
      const glm::vec2 uv = uvs ? mesh.cornerUvs[3 * t + std::size_t(c)] : glm::vec2(0.0f);
      const auto key = std::pair(v, std::pair(uv.x, uv.y));
      auto [it, fresh] = made.emplace(key, std::uint32_t(piece.source.size()));
      if (fresh) {
        piece.source.push_back(v);
        if (uvs) piece.uvs.push_back(uv);
      }
      piece.indices.push_back(it->second);
    }
}

tinygltf::Value stringArray(const std::vector<std::string>& names) {
  tinygltf::Value::Array array;
  for (const std::string& n : names) array.emplace_back(n);
  return tinygltf::Value(std::move(array));
}

class GlbWriter {
 public:
  GlbWriter(const model::Avatar& avatar, const face::FaceModel* face, const GltfOptions& options)
      : avatar_(avatar), face_(face), options_(options), rig_(*avatar.rig()), buffers_(model_) {}

  Result<GltfSummary> write(const std::filesystem::path& file) {
    scale_ = avatar_.metresPerUnit;
    if (options_.targets) baked_ = options_.targets;
    else if (face_) baked_ = &ownTargets_.emplace(bakeTargets(avatar_, *face_, options_.progress));
    else baked_ = &ownTargets_.emplace();
    eyes_ = eyesOf(avatar_, rig_);
    exposure_ = bakeExposure(avatar_);
    std::vector<glm::mat4> bindPose;
    if (options_.vrm) bindPose = poseForVrm();
    skeleton_ = humanoidSkeleton(rig_, eyes_ ? std::optional(eyes_->first) : std::nullopt, eyes_ ? eyes_->second : 0, bindPose);
    for (const HumanoidJoint& j : skeleton_.joints) summary_.jointNames.push_back(j.name);
    for (const TargetRecipe& r : baked_->recipes) summary_.targetNames.push_back(r.name);

    model_.asset.version = "2.0";
    model_.asset.generator = std::string("Avatara ") + kVersion;
    AVATARA_CHECK(addMaterials());
    const int armature = addNode("Armature");
    model_.scenes.emplace_back();
    model_.scenes[0].name = avatar_.name;
    model_.scenes[0].nodes = {armature};
    model_.defaultScene = 0;
    addSkeleton(armature);
    AVATARA_CHECK(addMeshes(armature));
    if (options_.animation) addAnimation(*options_.animation);
    if (options_.vrm) addVrm();

    tinygltf::TinyGLTF writer;
    std::ostringstream out;
    if (!writer.WriteGltfSceneToStream(&model_, out, false, true)) return errorAt(file.string(), "tinygltf could not write the model");
    const std::string bytes = out.str();
    AVATARA_CHECK(writeFileAtomically(file, bytes));
    summary_.bytes = bytes.size();
    summary_.joints = skeleton_.joints.size();
    summary_.targets = baked_->recipes.size();
    return summary_;
  }

 private:
  // The T-pose a VRM is bound in: the rig's joints turned (tPose), the meshes skinned into it by
  // Avatara's own evaluator (the shoulders with dual quaternions), the whole lifted or lowered
  // so the soles touch y = 0. The face's targets stay valid: T-posing turns no joint of the head.
  std::vector<glm::mat4> poseForVrm() {
    std::vector<glm::mat4> joints = tPose(rig_);
    bindFrame_ = model::restFrame(avatar_);
    player::AvatarEvaluator(avatar_, nullptr).evaluate(nullptr, joints, *bindFrame_);
    float lowest = INFINITY;
    for (const model::MeshFrame& m : bindFrame_->meshes)
      for (const glm::vec3& p : m.positions) lowest = std::min(lowest, p.y);
    const glm::vec3 lift(0.0f, std::isfinite(lowest) ? -lowest : 0.0f, 0.0f);
    for (model::MeshFrame& m : bindFrame_->meshes)
      for (glm::vec3& p : m.positions) p += lift;
    for (glm::mat4& j : joints) j[3] += glm::vec4(lift, 0.0f);
    if (eyes_)
      for (glm::vec3& c : eyes_->first) c += lift;
    return joints;
  }

  void addVrm() {
    VrmInputs inputs;
    inputs.meta = options_.vrm;
    inputs.avatarName = avatar_.name;
    inputs.morphingNodes = morphingNodes_;
    inputs.targetNames = summary_.targetNames;
    std::optional<std::size_t> head;
    for (std::size_t j = 0; j < skeleton_.joints.size(); ++j) {
      inputs.joints.emplace_back(skeleton_.joints[j].name, int(firstJointNode_ + j));
      if (skeleton_.joints[j].name == "Head") head = j;
    }
    if (head && skeleton_.eyes[0] && skeleton_.eyes[1]) {
      const glm::vec3 between = 0.5f * (skeleton_.joints[*skeleton_.eyes[0]].position + skeleton_.joints[*skeleton_.eyes[1]].position);
      inputs.lookAtOffset = (between - skeleton_.joints[*head].position) * scale_;
    }
    model_.extensionsUsed.push_back("VRMC_vrm");
    model_.extensions["VRMC_vrm"] = vrmExtension(inputs);
  }

  int addNode(std::string name) {
    tinygltf::Node node;
    node.name = std::move(name);
    model_.nodes.push_back(std::move(node));
    return int(model_.nodes.size() - 1);
  }

  // The materials some mesh uses, in the avatar's order.
  Status addMaterials() {
    std::set<std::string> used;
    for (std::size_t m = 0; m < countMeshes(); ++m) used.insert(avatar_.meshAt(m)->material);
    for (const model::Material& m : avatar_.materials) {
      if (!used.count(m.id)) continue;
      tinygltf::Material material;
      material.name = m.id;
      const glm::vec3 colour = linearFromSrgb(m.diffuse);
      material.pbrMetallicRoughness.baseColorFactor = {colour.x, colour.y, colour.z, 1.0};
      material.pbrMetallicRoughness.metallicFactor = 0.0;
      material.pbrMetallicRoughness.roughnessFactor = roughness(m);
      // Avatara lights both sides of a surface (the lining of the lips, a shell's inside).
      material.doubleSided = true;
      if (!m.diffuseMap.empty()) {
        auto image = addImage(m.diffuseMap, m.hue, m.saturation);
        if (!image) return image.error();
        material.pbrMetallicRoughness.baseColorTexture.index = addTexture(image->first);
        material.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
        if (image->second) {
          material.alphaMode = "MASK";
          material.alphaCutoff = 0.5;
        }
      }
      materialIndex_[m.id] = int(model_.materials.size());
      model_.materials.push_back(std::move(material));
    }
    return Done{};
  }

  // The image as glTF holds it (PNG, the material's grade baked in) and whether it cuts out.
  Result<std::pair<int, bool>> addImage(const model::TextureImage& texture, float hue, float saturation) {
    std::string bytes;
    if (!texture.encoded.empty()) bytes.assign(texture.encoded.begin(), texture.encoded.end());
    else {
      auto read = readFileBounded(texture.file, limits::kMaxTextureBytes, "texture");
      if (!read) return read.error();
      bytes = std::move(*read);
    }
    auto prepared = prepareTexture(bytes, hue, saturation);
    if (!prepared) return errorAt(texture.file.empty() ? texture.name : texture.file.string(), prepared.error().message);
    return std::pair(storeImage(texture.name, prepared->png), prepared->cutout);
  }

  // The same picture used by two materials is stored once.
  int storeImage(const std::string& name, const std::string& png) {
    if (auto it = imageIndex_.find(png); it != imageIndex_.end()) return it->second;
    tinygltf::Image image;
    image.name = name;
    image.mimeType = "image/png";
    image.bufferView = buffers_.view(png.data(), png.size(), 0);
    model_.images.push_back(std::move(image));
    imageIndex_[png] = int(model_.images.size() - 1);
    return int(model_.images.size() - 1);
  }

  int addTexture(int image) {
    tinygltf::Texture texture;
    texture.source = image;
    model_.textures.push_back(texture);
    return int(model_.textures.size() - 1);
  }

  void addSkeleton(int armature) {
    const std::size_t first = model_.nodes.size();
    firstJointNode_ = first;
    const std::vector<LocalTransform> locals = restLocals(skeleton_, scale_);
    for (std::size_t j = 0; j < skeleton_.joints.size(); ++j) {
      tinygltf::Node node;
      node.name = skeleton_.joints[j].name;
      const LocalTransform& l = locals[j];
      node.translation = {l.translation.x, l.translation.y, l.translation.z};
      node.rotation = {l.rotation.x, l.rotation.y, l.rotation.z, l.rotation.w};
      model_.nodes.push_back(std::move(node));
    }
    tinygltf::Skin skin;
    skin.name = "skin";
    std::vector<glm::mat4> inverseBind;
    for (std::size_t j = 0; j < skeleton_.joints.size(); ++j) {
      const HumanoidJoint& joint = skeleton_.joints[j];
      const int node = int(first + j);
      skin.joints.push_back(node);
      if (joint.parent >= 0) model_.nodes[first + std::size_t(joint.parent)].children.push_back(node);
      else model_.nodes[std::size_t(armature)].children.push_back(node), skin.skeleton = node;
      const glm::mat4 bind = glm::translate(glm::mat4(1.0f), joint.position * scale_) * glm::mat4_cast(joint.orientation);
      inverseBind.push_back(glm::inverse(bind));
    }
    const int view = buffers_.view(inverseBind.data(), inverseBind.size() * sizeof(glm::mat4), 0);
    skin.inverseBindMatrices = buffers_.accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, inverseBind.size());
    model_.skins.push_back(std::move(skin));
  }

  // Each mesh's influences on the exported skeleton: the rig's weights for the skin and its
  // garments; the joint they ride on for rigid meshes; each eyeball on its eye joint. Made once
  // per mesh (the skin's head and body share them).
  const std::vector<body::VertexInfluences>& influences(std::size_t frameMesh) {
    if (auto it = influences_.find(frameMesh); it != influences_.end()) return it->second;
    const model::MeshInstance& mesh = *avatar_.meshAt(frameMesh);
    std::vector<body::VertexInfluences>& out = influences_[frameMesh];
    out.resize(mesh.mesh.vertexCount());
    const auto fromWeights = [&](const body::SkinWeights& weights) {
      for (std::uint32_t v = 0; v < out.size(); ++v) {
        const auto list = weights.of(v);
        for (std::size_t k = 0; k < list.size() && k < body::kMaxInfluences; ++k)
          out[v][k] = {std::uint16_t(skeleton_.fromRig[list[k].joint]), list[k].weight};
      }
    };
    if (mesh.id == rig_.mesh) fromWeights(rig_.weights);
    for (const body::SkinnedShell& shell : rig_.shells)
      if (shell.mesh == mesh.id) fromWeights(shell.weights);
    for (const body::RigidAttachment& a : rig_.attachments) {
      if (a.mesh != mesh.id) continue;
      for (std::uint32_t v = 0; v < out.size(); ++v) {
        std::size_t joint = skeleton_.fromRig[a.joint];
        if (a.eyes && skeleton_.eyes[0] && skeleton_.eyes[1]) joint = *skeleton_.eyes[mesh.mesh.positions[v].x < 0.0f ? 0 : 1];
        out[v][0] = {std::uint16_t(joint), 1.0f};
      }
    }
    return out;
  }

  std::vector<Piece> pieces() {
    std::vector<Piece> out;
    for (std::size_t m = 0; m < countMeshes(); ++m) {
      const model::MeshInstance& instance = *avatar_.meshAt(m);
      const bool morphs = std::binary_search(baked_->morphingMeshes.begin(), baked_->morphingMeshes.end(), m);
      if (morphs && instance.id == rig_.mesh) {
        // The skin: the triangles the face moves become the head, the rest the body; the
        // vertices where they meet are in both and move in neither.
        Piece head{.name = "Head", .frameMesh = m, .morphs = true}, body{.name = "Body", .frameMesh = m};
        const auto& moved = baked_->moved[m];
        for (std::size_t t = 0; t < instance.mesh.triangles.size(); ++t) {
          const auto& tri = instance.mesh.triangles[t];
          (moved[tri[0]] || moved[tri[1]] || moved[tri[2]] ? head : body).triangles.push_back(t);
        }
        out.push_back(std::move(head));
        out.push_back(std::move(body));
        continue;
      }
      Piece piece{.name = instance.id, .frameMesh = m, .morphs = morphs};
      piece.triangles.resize(instance.mesh.triangles.size());
      for (std::size_t t = 0; t < piece.triangles.size(); ++t) piece.triangles[t] = t;
      out.push_back(std::move(piece));
    }
    return out;
  }

  std::size_t countMeshes() const {
    std::size_t n = 0;
    for (const model::Part& p : avatar_.parts) n += p.geometry.meshes.size();
    return n;
  }

  Status addMeshes(int armature) {
    for (Piece& piece : pieces()) {
      if (piece.triangles.empty()) continue;
      const model::MeshInstance& instance = *avatar_.meshAt(piece.frameMesh);
      const geometry::Mesh& mesh = instance.mesh;
      buildVertices(mesh, piece);
      const std::size_t count = piece.source.size();

      std::vector<glm::vec3> positions(count), normals(count);
      // Bound at rest, or in the VRM's T-pose.
      const auto& restPositions = bindFrame_ ? bindFrame_->meshes[piece.frameMesh].positions : mesh.positions;
      const auto& restNormals = bindFrame_ ? bindFrame_->meshes[piece.frameMesh].normals : mesh.normals;
      for (std::size_t i = 0; i < count; ++i) {
        positions[i] = restPositions[piece.source[i]] * scale_;
        const glm::vec3 n = restNormals[piece.source[i]];
        normals[i] = glm::length(n) > 1e-12f ? glm::normalize(n) : glm::vec3(0, 0, 1);
      }
      tinygltf::Primitive primitive;
      primitive.mode = TINYGLTF_MODE_TRIANGLES;
      primitive.attributes["POSITION"] = buffers_.vec3s(positions, true);
      primitive.attributes["NORMAL"] = buffers_.vec3s(normals, false);
      if (!piece.uvs.empty()) {
        // glTF's texture origin is the image's top left; Avatara's (OpenGL's) its bottom left.
        std::vector<glm::vec2> uvs(piece.uvs);
        for (glm::vec2& uv : uvs) uv.y = 1.0f - uv.y;
        const int view = buffers_.view(uvs.data(), uvs.size() * sizeof(glm::vec2), kArrayBuffer);
        primitive.attributes["TEXCOORD_0"] = buffers_.accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, count);
      }
      int material = -1;
      if (auto it = materialIndex_.find(instance.material); it != materialIndex_.end()) material = it->second;
      // Vertex colours: the paint, where it cannot go into a texture, and the baked occlusion,
      // which glTF multiplies into the base colour.
      std::vector<glm::vec3> perVertex(count, glm::vec3(1.0f));
      bool coloured = false;
      if (auto texture = paintTexture(instance)) {
        material = *texture;
      } else if (auto colours = paintVertexColours(avatar_, instance); !colours.empty()) {
        for (std::size_t i = 0; i < count; ++i) perVertex[i] = colours[piece.source[i]];
        coloured = true;
        material = vertexColourMaterial(instance.material);
      }
      const model::Material* surface = avatar_.findMaterial(instance.material);
      const float strength = surface ? surface->occlusion : 1.0f;
      for (std::size_t i = 0; i < count; ++i) {
        const float factor = occlusionFactor(exposure_[piece.frameMesh][piece.source[i]], strength);
        if (factor < 0.995f) coloured = true;
        perVertex[i] *= factor;
      }
      if (coloured) primitive.attributes["COLOR_0"] = buffers_.vec3s(perVertex, false);
      primitive.material = material;

      addSkinAttributes(piece, primitive);

      const int indexView = buffers_.view(piece.indices.data(), piece.indices.size() * sizeof(std::uint32_t), kElementArrayBuffer);
      primitive.indices = buffers_.accessor(indexView, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, piece.indices.size());

      tinygltf::Mesh gltfMesh;
      gltfMesh.name = piece.name;
      if (piece.morphs) addTargets(piece, primitive, gltfMesh);
      gltfMesh.primitives.push_back(std::move(primitive));
      model_.meshes.push_back(std::move(gltfMesh));

      const int node = addNode(piece.name);
      model_.nodes[std::size_t(node)].mesh = int(model_.meshes.size() - 1);
      model_.nodes[std::size_t(node)].skin = 0;
      model_.nodes[std::size_t(armature)].children.push_back(node);

      ++summary_.meshes;
      summary_.vertices += count;
      summary_.triangles += piece.triangles.size();
      if (piece.morphs) summary_.morphingMeshes.push_back(piece.name), morphingNodes_.push_back(node);
    }
    return Done{};
  }

  // The material of a mesh whose painted regions are baked into a texture (made once per mesh,
  // shared by its pieces), or nothing if it has none or no texture coordinates.
  std::optional<int> paintTexture(const model::MeshInstance& instance) {
    const std::string name = instance.id + "-painted";
    if (auto it = materialIndex_.find(name); it != materialIndex_.end()) return it->second;
    auto png = bakePaintTexture(avatar_, instance, kPaintTextureSize);
    if (!png) return std::nullopt;
    return derivedMaterial(instance.material, name, addTexture(storeImage(name, *png)));
  }

  // A material whose colour the vertices carry (COLOR_0 shows as it is).
  int vertexColourMaterial(const std::string& id) {
    const std::string name = (id.empty() ? std::string("skin") : id) + "-painted";
    if (auto it = materialIndex_.find(name); it != materialIndex_.end()) return it->second;
    return derivedMaterial(id, name, std::nullopt);
  }

  // A copy of material `id` named `name`, its colour factor white (the texture or the vertices
  // carry the colour).
  int derivedMaterial(const std::string& id, const std::string& name, std::optional<int> texture) {
    tinygltf::Material material;
    if (auto it = materialIndex_.find(id); it != materialIndex_.end()) material = model_.materials[std::size_t(it->second)];
    material.name = name;
    material.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
    if (texture) material.pbrMetallicRoughness.baseColorTexture.index = *texture;
    materialIndex_[name] = int(model_.materials.size());
    model_.materials.push_back(std::move(material));
    return materialIndex_[name];
  }

  void addSkinAttributes(const Piece& piece, tinygltf::Primitive& primitive) {
    const auto& influences = this->influences(piece.frameMesh);
    const std::size_t count = piece.source.size();
    std::vector<std::uint16_t> joints(4 * count, 0);
    std::vector<float> weights(4 * count, 0.0f);
    for (std::size_t i = 0; i < count; ++i) {
      body::VertexInfluences list = influences[piece.source[i]];
      std::sort(list.begin(), list.end(), [](const body::Influence& a, const body::Influence& b) { return a.weight > b.weight; });
      float sum = 0.0f;
      for (const body::Influence& f : list) sum += std::max(f.weight, 0.0f);
      if (sum <= 0.0f) list = {body::Influence{0, 1.0f}}, sum = 1.0f;
      // Normalised so the sum is 1 in float arithmetic: the largest takes what the others leave.
      float rest = 0.0f;
      for (int k = 1; k < 4; ++k) {
        const float w = std::max(list[std::size_t(k)].weight, 0.0f) / sum;
        weights[4 * i + std::size_t(k)] = w;
        joints[4 * i + std::size_t(k)] = w > 0.0f ? list[std::size_t(k)].joint : 0;
        rest += w;
      }
      weights[4 * i] = 1.0f - rest;
      joints[4 * i] = list[0].joint;
    }
    const int jointView = buffers_.view(joints.data(), joints.size() * sizeof(std::uint16_t), kArrayBuffer);
    primitive.attributes["JOINTS_0"] = buffers_.accessor(jointView, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, count);
    const int weightView = buffers_.view(weights.data(), weights.size() * sizeof(float), kArrayBuffer);
    primitive.attributes["WEIGHTS_0"] = buffers_.accessor(weightView, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, count);
  }

  void addTargets(const Piece& piece, tinygltf::Primitive& primitive, tinygltf::Mesh& mesh) {
    // The frame vertex → the glTF vertices made from it (a seam vertex makes several).
    std::map<std::uint32_t, std::vector<std::uint32_t>> copies;
    for (std::uint32_t i = 0; i < piece.source.size(); ++i) copies[piece.source[i]].push_back(i);
    for (std::size_t t = 0; t < baked_->recipes.size(); ++t) {
      const MeshDelta& delta = baked_->deltas[t][piece.frameMesh];
      std::vector<std::pair<std::uint32_t, std::size_t>> entries;  // glTF vertex, index into delta
      for (std::size_t k = 0; k < delta.vertices.size(); ++k)
        if (auto it = copies.find(delta.vertices[k]); it != copies.end())
          for (std::uint32_t copy : it->second) entries.emplace_back(copy, k);
      std::sort(entries.begin(), entries.end());
      std::vector<std::uint32_t> indices;
      std::vector<glm::vec3> positions, normals;
      for (const auto& [vertex, k] : entries) {
        indices.push_back(vertex);
        positions.push_back(delta.positions[k] * scale_);
        normals.push_back(delta.normals[k]);
      }
      const std::string& name = baked_->recipes[t].name;
      std::map<std::string, int> target;
      target["POSITION"] = buffers_.deltas(piece.source.size(), indices, positions, true, name);
      target["NORMAL"] = buffers_.deltas(piece.source.size(), indices, normals, false, name);
      primitive.targets.push_back(std::move(target));
      mesh.weights.push_back(0.0);
    }
    tinygltf::Value::Object extras;
    extras["targetNames"] = stringArray(summary_.targetNames);
    mesh.extras = tinygltf::Value(std::move(extras));
  }

  // The performance as one animation: each joint's translation and rotation where they move,
  // every morphing mesh's weights, sampled at the performance's frames and played linearly; the
  // words and visemes in its extras.
  void addAnimation(const SampledPerformance& sampled) {
    tinygltf::Animation animation;
    animation.name = sampled.name;
    const std::size_t frames = sampled.times.size();
    const int timeView = buffers_.view(sampled.times.data(), frames * sizeof(float), 0);
    const int input = buffers_.accessor(timeView, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, frames, "time");
    model_.accessors[std::size_t(input)].minValues = {sampled.times.front()};
    model_.accessors[std::size_t(input)].maxValues = {sampled.times.back()};

    // Local transforms, joint by joint, frame by frame.
    const std::size_t joints = skeleton_.joints.size();
    const JointTracks tracks = jointTracks(skeleton_, rig_, scale_, sampled);
    const auto& translations = tracks.translations;
    const auto& rotations = tracks.rotations;
    const auto addChannel = [&](int node, const char* path, int output) {
      tinygltf::AnimationSampler sampler;
      sampler.input = input;
      sampler.output = output;
      sampler.interpolation = "LINEAR";
      animation.samplers.push_back(sampler);
      tinygltf::AnimationChannel channel;
      channel.sampler = int(animation.samplers.size() - 1);
      channel.target_node = node;
      channel.target_path = path;
      animation.channels.push_back(channel);
    };
    for (std::size_t j = 0; j < joints; ++j) {
      const tinygltf::Node& node = model_.nodes[firstJointNode_ + j];
      const glm::vec3 restTranslation(float(node.translation[0]), float(node.translation[1]), float(node.translation[2]));
      const glm::quat restRotation(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2]));
      // A channel only where the joint moves: most fingers keep still, and every joint's
      // length does.
      const bool moves = std::any_of(translations[j].begin(), translations[j].end(),
                                     [&](const glm::vec3& t) { return glm::distance(t, restTranslation) > 1e-6f; });
      const bool turns = std::any_of(rotations[j].begin(), rotations[j].end(),
                                     [&](const glm::quat& q) { return 1.0f - std::fabs(glm::dot(q, restRotation)) > 1e-9f; });
      if (moves) {
        const int view = buffers_.view(translations[j].data(), frames * sizeof(glm::vec3), 0);
        addChannel(int(firstJointNode_ + j), "translation", buffers_.accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, frames));
      }
      if (turns) {
        std::vector<float> xyzw;
        for (const glm::quat& q : rotations[j]) xyzw.insert(xyzw.end(), {q.x, q.y, q.z, q.w});
        const int view = buffers_.view(xyzw.data(), xyzw.size() * sizeof(float), 0);
        addChannel(int(firstJointNode_ + j), "rotation", buffers_.accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, frames));
      }
      summary_.animatedJoints += moves || turns;
    }
    if (!sampled.weights.empty() && !morphingNodes_.empty()) {
      std::vector<float> weights;
      weights.reserve(frames * baked_->recipes.size());
      for (const auto& frame : sampled.weights) weights.insert(weights.end(), frame.begin(), frame.end());
      const int view = buffers_.view(weights.data(), weights.size() * sizeof(float), 0);
      const int output = buffers_.accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, weights.size(), "weights");
      for (int node : morphingNodes_) addChannel(node, "weights", output);
    }

    // The timings, for a player that shows subtitles or drives its own visemes.
    const auto marks = [](const std::vector<TimedMark>& list, bool visemes) {
      tinygltf::Value::Array array;
      for (const TimedMark& m : list) {
        tinygltf::Value::Object o;
        o[visemes ? "viseme" : "text"] = tinygltf::Value(m.text);
        if (visemes) o["id"] = tinygltf::Value(m.viseme);
        o["start"] = tinygltf::Value(m.start);
        o["end"] = tinygltf::Value(m.end);
        array.emplace_back(std::move(o));
      }
      return tinygltf::Value(std::move(array));
    };
    tinygltf::Value::Object extras;
    if (!sampled.audio.empty()) extras["audio"] = tinygltf::Value(sampled.audio);
    extras["fps"] = tinygltf::Value(sampled.fps);
    extras["speechStart"] = tinygltf::Value(sampled.lead);
    extras["words"] = marks(sampled.words, false);
    extras["visemes"] = marks(sampled.visemes, true);
    animation.extras = tinygltf::Value(std::move(extras));
    model_.animations.push_back(std::move(animation));
    summary_.animationFrames = frames;
  }

  const model::Avatar& avatar_;
  const face::FaceModel* face_;
  const GltfOptions& options_;
  const body::Rig& rig_;
  tinygltf::Model model_;
  BufferBuilder buffers_;
  float scale_ = 1.0f;
  const BakedTargets* baked_ = nullptr;  // the caller's, or ownTargets_
  std::optional<BakedTargets> ownTargets_;
  std::vector<std::vector<float>> exposure_;  // per frame mesh and vertex
  std::optional<std::pair<std::array<glm::vec3, 2>, std::size_t>> eyes_;
  std::optional<model::AvatarFrame> bindFrame_;  // the meshes in the VRM's T-pose
  HumanoidSkeleton skeleton_;
  std::map<std::string, int> materialIndex_;
  std::map<std::string, int> imageIndex_;  // by the encoded bytes
  std::map<std::size_t, std::vector<body::VertexInfluences>> influences_;  // by frame mesh
  std::size_t firstJointNode_ = 0;
  std::vector<int> morphingNodes_;
  GltfSummary summary_;
};

}  // namespace

Result<GltfSummary> writeGlb(const model::Avatar& avatar, const face::FaceModel* face, const std::filesystem::path& file,
                             const GltfOptions& options) {
  if (!avatar.rig()) return errorAt(avatar.description.string(), "the avatar has no <skeleton>; a glTF export needs its rig (avatara rig)");
  if (options.vrm && options.animation)
    return errorAt(file.string(), "a VRM holds no animation (VRM keeps motion in .vrma files); export the sentence as .glb");
  if (options.vrm && options.vrm->authors.empty()) return errorAt(file.string(), "a VRM names at least one author");
  if (options.animation && !options.targets)
    return errorAt(file.string(), "an animation's weights are of baked targets; give the targets it was sampled with");
  return GlbWriter(avatar, face, options).write(file);
}

Result<GltfSummary> writeVrm(const model::Avatar& avatar, const face::FaceModel* face, const std::filesystem::path& file,
                             const VrmMeta& meta, GltfOptions options) {
  options.vrm = &meta;
  return writeGlb(avatar, face, file, options);
}

std::optional<std::string> GlbExporter::missing(const io::ExportSubject& subject) const {
  if (!subject.avatar) return "an avatar";
  if (!subject.avatar->rig()) return "an avatar with a rig";
  return std::nullopt;
}

Status GlbExporter::write(const io::ExportSubject& subject, const std::filesystem::path& file) const {
  auto written = writeGlb(*subject.avatar, subject.face, file);
  if (!written) return written.error();
  return Done{};
}

}  // namespace avatara::gltf
