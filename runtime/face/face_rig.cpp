#include "runtime/face/face_rig.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "runtime/geometry/mesh.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::face {

namespace {

Result<model::Region> selectOn(const MuscleLayout& layout, const std::string& regionName, const std::string& what,
                               const model::MeshInstance& mesh) {
  const NamedRegion* named = layout.findRegion(regionName);
  const std::string misfit =
      model::checkVertexShapes(named->definition, mesh.mesh.vertexCount(), geometry::meshSignature(mesh.mesh));
  if (!misfit.empty())
    return errorAt(layout.file.string(), "region '" + regionName + "' does not fit mesh '" + mesh.id + "': " + misfit);
  model::Region region = model::selectRegion(named->definition, mesh.mesh.positions, mesh.mesh.normals);
  if (region.vertices.empty())
    return errorAt(layout.file.string(), "region '" + regionName + "' of " + what + " selects no vertex of mesh '" +
                                             mesh.id + "'");
  return region;
}

std::vector<float> denseWeights(const model::Region& region, std::size_t count) {
  std::vector<float> weights(count, 0.0f);
  for (std::size_t i = 0; i < region.vertices.size(); ++i) weights[region.vertices[i]] = region.weights[i];
  return weights;
}

}  // namespace

Result<FaceRig> FaceRig::bind(const MuscleLayout& layout, const model::Avatar& avatar) {
  FaceRig rig;
  const auto face = avatar.meshIndex(layout.mesh);
  if (!face) return errorAt(layout.file.string(), "the avatar has no mesh '" + layout.mesh + "' for the muscles");
  rig.faceMesh_ = *face;
  rig.meshes_.push_back(*face);
  const model::MeshInstance& faceMesh = *avatar.meshAt(*face);
  const auto& rest = faceMesh.mesh.positions;

  auto restrictTo = [&](const std::string& region, const std::string& what) -> Result<std::vector<float>> {
    if (region.empty()) return std::vector<float>{};
    AVATARA_TRY(selected, selectOn(layout, region, what, faceMesh));
    return denseWeights(selected, rest.size());
  };

  for (const LinearMuscleSpec& spec : layout.linear) {
    AVATARA_TRY(weights, restrictTo(spec.region, "muscle '" + spec.muscle.name + "'"));
    rig.channels_.push_back({spec.muscle.name, ChannelKind::LinearMuscle, rig.fields_.size()});
    rig.fields_.push_back(face::bind(spec.muscle, rest, weights));
  }
  for (const SphincterSpec& spec : layout.sphincters) {
    AVATARA_TRY(weights, restrictTo(spec.region, "sphincter '" + spec.muscle.name + "'"));
    rig.channels_.push_back({spec.muscle.name, ChannelKind::Sphincter, rig.fields_.size()});
    rig.fields_.push_back(face::bind(spec.muscle, rest, weights));
  }
  for (const RotatorSpec& spec : layout.rotators) {
    std::vector<BoundRotation> bound;
    for (const RotatorTarget& target : spec.targets) {
      const auto index = avatar.meshIndex(target.mesh);
      if (!index)
        return errorAt(layout.file.string(), "rotator '" + spec.rotator.name + "' turns mesh '" + target.mesh +
                                                 "', which the avatar does not have");
      const model::MeshInstance& mesh = *avatar.meshAt(*index);
      BoundRotation rotation;
      rotation.mesh = static_cast<std::uint32_t>(*index);
      rotation.pivot = spec.rotator.pivot;
      if (target.region.empty()) {
        rotation.vertices.resize(mesh.mesh.vertexCount());
        for (std::size_t v = 0; v < rotation.vertices.size(); ++v) rotation.vertices[v] = static_cast<std::uint32_t>(v);
        rotation.weights.assign(rotation.vertices.size(), 1.0f);
        rotation.rigid = true;
      } else {
        AVATARA_TRY(region, selectOn(layout, target.region, "rotator '" + spec.rotator.name + "'", mesh));
        rotation.vertices = std::move(region.vertices);
        rotation.weights = std::move(region.weights);
      }
      // A mesh that bends gets its normals recomputed each frame; one turned whole, turns them.
      if (!rotation.rigid && std::find(rig.meshes_.begin(), rig.meshes_.end(), *index) == rig.meshes_.end())
        rig.meshes_.push_back(*index);
      bound.push_back(std::move(rotation));
    }
    std::vector<BoundSlide> slides;
    for (const RotatorSlide& slide : spec.slides) {
      const auto index = avatar.meshIndex(slide.mesh);
      if (!index)
        return errorAt(layout.file.string(), "rotator '" + spec.rotator.name + "' slides mesh '" + slide.mesh +
                                                 "', which the avatar does not have");
      BoundSlide carried{*index, {}, {}};
      if (slide.region.empty()) {
        const std::size_t n = avatar.meshAt(*index)->mesh.vertexCount();
        for (std::size_t v = 0; v < n; ++v) carried.vertices.push_back(std::uint32_t(v));
        carried.offsets.assign(n, slide.offset);
      } else {
        AVATARA_TRY(region, selectOn(layout, slide.region, "rotator '" + spec.rotator.name + "'", *avatar.meshAt(*index)));
        carried.vertices = std::move(region.vertices);
        for (float w : region.weights) carried.offsets.push_back(w * slide.offset);
      }
      // A whole mesh carried along keeps its normals; a region slid over the rest bends it.
      if (!slide.region.empty() && std::find(rig.meshes_.begin(), rig.meshes_.end(), *index) == rig.meshes_.end())
        rig.meshes_.push_back(*index);
      slides.push_back(std::move(carried));
    }
    rig.slides_.push_back(std::move(slides));
    const ChannelKind kind = spec.rotator.kind == RotatorKind::Jaw      ? ChannelKind::Jaw
                             : spec.rotator.kind == RotatorKind::Eyelid ? ChannelKind::Eyelid
                             : spec.rotator.kind == RotatorKind::Lip    ? ChannelKind::Lip
                                                                        : ChannelKind::Tongue;
    rig.channels_.push_back({spec.rotator.name, kind, rig.rotators_.size()});
    rig.rotators_.push_back(spec.rotator);
    rig.rotations_.push_back(std::move(bound));
  }
  rig.findNormalPatches(avatar);
  return rig;
}

void FaceRig::findNormalPatches(const model::Avatar& avatar) {
  patches_.clear();
  for (std::size_t mesh : meshes_) {
    const geometry::Mesh& m = avatar.meshAt(mesh)->mesh;
    std::vector<char> moved(m.vertexCount(), 0), inPatch(m.vertexCount(), 0);
    const auto mark = [&](const std::vector<std::uint32_t>& vertices) {
      for (std::uint32_t v : vertices) moved[v] = 1;
    };
    if (mesh == faceMesh_)
      for (const BoundField& field : fields_) mark(field.vertices);
    for (const auto& targets : rotations_)
      for (const BoundRotation& rotation : targets)
        if (rotation.mesh == mesh) mark(rotation.vertices);
    for (const auto& carried : slides_)
      for (const BoundSlide& slide : carried)
        if (slide.mesh == mesh) mark(slide.vertices);
    for (const geometry::Triangle& t : m.triangles)
      if (moved[t[0]] || moved[t[1]] || moved[t[2]]) inPatch[t[0]] = inPatch[t[1]] = inPatch[t[2]] = 1;
    NormalPatch patch;
    patch.mesh = mesh;
    for (std::uint32_t v = 0; v < m.vertexCount(); ++v)
      if (inPatch[v]) patch.vertices.push_back(v);
    for (std::uint32_t t = 0; t < m.triangleCount(); ++t) {
      const geometry::Triangle& tri = m.triangles[t];
      const std::uint8_t corners = std::uint8_t((inPatch[tri[0]] ? 1 : 0) | (inPatch[tri[1]] ? 2 : 0) | (inPatch[tri[2]] ? 4 : 0));
      if (!corners) continue;
      patch.triangles.push_back(t);
      patch.corners.push_back(corners);
    }
    geometry::computeVertexNormals(m.positions, m.triangles, patch.rest);
    patches_.push_back(std::move(patch));
  }
}

void FaceRig::updateNormals(model::AvatarFrame& frame) const {
  for (const NormalPatch& patch : patches_) {
    model::MeshFrame& m = frame.meshes[patch.mesh];
    const std::vector<geometry::Triangle>& triangles = m.instance->mesh.triangles;
    std::copy(patch.rest.begin(), patch.rest.end(), m.normals.begin());
    for (std::uint32_t v : patch.vertices) m.normals[v] = glm::vec3(0.0f);
    // The same sums in the same order as computeVertexNormals makes for these vertices.
    for (std::size_t i = 0; i < patch.triangles.size(); ++i) {
      const geometry::Triangle& t = triangles[patch.triangles[i]];
      const glm::vec3& a = m.positions[t[0]];
      const glm::vec3 n = glm::cross(m.positions[t[1]] - a, m.positions[t[2]] - a);
      const std::uint8_t corners = patch.corners[i];
      if (corners & 1) m.normals[t[0]] += n;
      if (corners & 2) m.normals[t[1]] += n;
      if (corners & 4) m.normals[t[2]] += n;
    }
    for (std::uint32_t v : patch.vertices) {
      glm::vec3& n = m.normals[v];
      const float length = glm::length(n);
      n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
    }
  }
}

std::optional<std::size_t> FaceRig::channel(const std::string& name) const {
  for (std::size_t i = 0; i < channels_.size(); ++i)
    if (channels_[i].name == name) return i;
  return std::nullopt;
}

Status FaceRig::rebindLinear(const MuscleLayout& layout, const model::Avatar& avatar, const std::string& name) {
  const auto channel = this->channel(name);
  const LinearMuscleSpec* spec = nullptr;
  for (const LinearMuscleSpec& s : layout.linear)
    if (s.muscle.name == name) spec = &s;
  if (!channel || !spec || channels_[*channel].kind != ChannelKind::LinearMuscle)
    return errorAt(layout.file.string(), "no bound linear muscle '" + name + "' to rebind");
  const model::MeshInstance& mesh = *avatar.meshAt(faceMesh_);
  std::vector<float> weights;
  if (!spec->region.empty()) {
    AVATARA_TRY(selected, selectOn(layout, spec->region, "muscle '" + name + "'", mesh));
    weights = denseWeights(selected, mesh.mesh.vertexCount());
  }
  fields_[channels_[*channel].index] = face::bind(spec->muscle, mesh.mesh.positions, weights);
  findNormalPatches(avatar);  // the muscle may reach other vertices now
  return success();
}

const BoundField* FaceRig::field(std::size_t channel) const {
  const Channel& c = channels_[channel];
  if (c.kind != ChannelKind::LinearMuscle && c.kind != ChannelKind::Sphincter) return nullptr;
  return &fields_[c.index];
}

const Rotator* FaceRig::rotator(std::size_t channel) const {
  const Channel& c = channels_[channel];
  return isRotator(c.kind) ? &rotators_[c.index] : nullptr;
}

void FaceRig::clamp(FacePose& pose) const {
  pose.values.resize(channels_.size(), 0.0f);
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    float& v = pose.values[i];
    if (const Rotator* r = rotator(i)) v = r->clamp(v);
    else v = std::clamp(v, 0.0f, 1.0f);
  }
}

void FaceRig::apply(const FacePose& pose, model::AvatarFrame& frame) const {
  auto& face = frame.meshes[faceMesh_].positions;
  for (std::size_t i = 0; i < channels_.size() && i < pose.values.size(); ++i) {
    const Channel& c = channels_[i];
    if (c.kind == ChannelKind::LinearMuscle || c.kind == ChannelKind::Sphincter) fields_[c.index].apply(face, pose.values[i]);
  }
  for (std::size_t i = 0; i < channels_.size() && i < pose.values.size(); ++i) {
    const Channel& c = channels_[i];
    if (!isRotator(c.kind)) continue;
    for (const BoundRotation& rotation : rotations_[c.index])
      rotation.apply(frame.meshes[rotation.mesh].positions, frame.meshes[rotation.mesh].normals, pose.values[i]);
    const float maxAngle = rotators_[c.index].maxAngle;
    if (maxAngle <= 0.0f || pose.values[i] <= 0.0f) continue;
    const float share = pose.values[i] / maxAngle;
    for (const BoundSlide& slide : slides_[c.index]) {
      auto& positions = frame.meshes[slide.mesh].positions;
      for (std::size_t v = 0; v < slide.vertices.size(); ++v) positions[slide.vertices[v]] += share * slide.offsets[v];
    }
  }
}

std::size_t FaceRig::boundVertexCount() const {
  std::size_t n = 0;
  for (const auto& f : fields_) n += f.vertices.size();
  for (const auto& r : rotations_)
    for (const auto& b : r) n += b.vertices.size();
  return n;
}

void evaluate(const model::Avatar& avatar, const FaceRig& rig, const FacePose& pose, model::AvatarFrame& frame) {
  model::resetToRest(avatar, frame);
  rig.apply(pose, frame);
  rig.updateNormals(frame);
}

}  // namespace avatara::face
