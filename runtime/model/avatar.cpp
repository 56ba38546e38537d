#include "runtime/model/avatar.h"

#include "runtime/body/rig.h"

namespace avatara::model {

const char* toString(PartKind kind) {
  switch (kind) {
    case PartKind::Head: return "head";
    case PartKind::Body: return "body";
    case PartKind::Accessory: return "accessory";
  }
  return "body";
}

std::optional<PartKind> partKindFromString(const std::string& text) {
  if (text == "head") return PartKind::Head;
  if (text == "body") return PartKind::Body;
  if (text == "accessory") return PartKind::Accessory;
  return std::nullopt;
}

const Part* Avatar::findPart(const std::string& partName) const {
  for (const Part& part : parts)
    if (part.name == partName) return &part;
  return nullptr;
}

const MeshInstance* Avatar::findMesh(const std::string& id) const {
  for (const Part& part : parts)
    for (const MeshInstance& mesh : part.geometry.meshes)
      if (mesh.id == id) return &mesh;
  return nullptr;
}

std::optional<std::size_t> Avatar::meshIndex(const std::string& id) const {
  std::size_t index = 0;
  for (const Part& part : parts)
    for (const MeshInstance& mesh : part.geometry.meshes) {
      if (mesh.id == id) return index;
      ++index;
    }
  return std::nullopt;
}

const MeshInstance* Avatar::meshAt(std::size_t index) const {
  for (const Part& part : parts) {
    if (index < part.geometry.meshes.size()) return &part.geometry.meshes[index];
    index -= part.geometry.meshes.size();
  }
  return nullptr;
}

const Region* Avatar::findRegion(const std::string& id) const {
  for (const Part& part : parts)
    for (const Region& region : part.geometry.regions)
      if (region.id == id) return &region;
  return nullptr;
}

const Landmark* Avatar::findLandmark(const std::string& landmarkName) const {
  for (const Part& part : parts)
    for (const Landmark& landmark : part.geometry.landmarks)
      if (landmark.name == landmarkName) return &landmark;
  return nullptr;
}

const Material* Avatar::findMaterial(const std::string& id) const {
  for (const Material& material : materials)
    if (material.id == id) return &material;
  return nullptr;
}

const body::Rig* Avatar::rig() const {
  for (const Part& part : parts)
    if (part.motion.rig) return part.motion.rig.get();
  return nullptr;
}

std::filesystem::path Avatar::jointMaps() const {
  for (const Part& part : parts)
    if (part.motion.rig) return part.motion.jointMaps;
  return {};
}

std::filesystem::path Avatar::phonemeMap(const std::string& language) const {
  for (const Part& part : parts)
    if (auto it = part.motion.phonemeMaps.find(language); it != part.motion.phonemeMaps.end()) return it->second;
  return {};
}

std::filesystem::path Avatar::recognizerPhonemeMap(const std::string& language) const {
  for (const Part& part : parts)
    if (auto it = part.motion.recognizerPhonemeMaps.find(language); it != part.motion.recognizerPhonemeMaps.end()) return it->second;
  return {};
}

std::filesystem::path Avatar::visemeClassifier(const std::string& language) const {
  for (const Part& part : parts)
    if (auto it = part.motion.visemeClassifiers.find(language); it != part.motion.visemeClassifiers.end()) return it->second;
  return {};
}

std::map<std::string, std::filesystem::path> Avatar::phonemeMaps() const {
  std::map<std::string, std::filesystem::path> all;
  for (const Part& part : parts) all.insert(part.motion.phonemeMaps.begin(), part.motion.phonemeMaps.end());
  return all;
}

std::map<std::string, speech::ReadingFiles> Avatar::readings() const {
  std::map<std::string, speech::ReadingFiles> all;
  for (const Part& part : parts) all.insert(part.motion.readings.begin(), part.motion.readings.end());
  return all;
}

std::map<std::string, std::filesystem::path> Avatar::behaviourRules() const {
  std::map<std::string, std::filesystem::path> all;
  for (const Part& part : parts) all.insert(part.motion.behaviourRules.begin(), part.motion.behaviourRules.end());
  return all;
}

geometry::Aabb Avatar::bounds() const {
  geometry::Aabb box;
  for (const Part& part : parts)
    for (const MeshInstance& mesh : part.geometry.meshes) box.extend(mesh.mesh.bounds());
  return box;
}

std::size_t Avatar::vertexCount() const {
  std::size_t n = 0;
  for (const Part& part : parts)
    for (const MeshInstance& mesh : part.geometry.meshes) n += mesh.mesh.vertexCount();
  return n;
}

std::size_t Avatar::triangleCount() const {
  std::size_t n = 0;
  for (const Part& part : parts)
    for (const MeshInstance& mesh : part.geometry.meshes) n += mesh.mesh.triangleCount();
  return n;
}

}  // namespace avatara::model
