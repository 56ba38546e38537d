// The multi-layered avatar of the paper (section 4.2): parts (head, body, accessories), each
// with a geometry model (meshes, regions, landmarks), a motion model (the deformers that move
// its vertices, in order) and a render model (materials bound to meshes and regions).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "runtime/geometry/mesh.h"
#include "runtime/model/material.h"
#include "runtime/model/region.h"
#include "runtime/physics/mass_spring.h"
#include "runtime/speech/reading_files.h"
#include "runtime/fwd.h"

namespace avatara::model {

enum class PartKind { Head, Body, Accessory };
const char* toString(PartKind kind);
std::optional<PartKind> partKindFromString(const std::string& text);

// A named point an animator placed (or that was snapped to the mesh): the nose tip, the
// mouth corners, the eye centres. Used to frame cameras and, later, to fit muscles and bones.
struct Landmark {
  std::string name;
  std::string mesh;                  // mesh it was snapped to, or empty for a free point
  std::optional<std::uint32_t> vertex;
  glm::vec3 position{0.0f};
};

struct MeshInstance {
  std::string id;
  std::filesystem::path source;      // the resolved file it came from
  geometry::Mesh mesh;               // rest geometry
  std::string material;              // id in the avatar's material table
};

struct GeometryModel {
  std::vector<MeshInstance> meshes;
  std::vector<Region> regions;
  std::vector<Landmark> landmarks;
};

// The files that author a head's motion model: its muscle layout and the knowledge bases that
// turn action units, expressions and visemes into muscle contractions (runtime/face).
struct FaceFiles {
  std::filesystem::path muscles, actionUnits, expressions, visemes;
  bool empty() const { return muscles.empty(); }
};

// A mesh moved by the mass-spring model (runtime/physics): hair or cloth, its static section
// carried by the skeleton (its <attach> joint), the rest simulated. Each vertex follows a
// particle (a ribbon's two edges follow its strand's centre line), keeping its offset from it as
// the skeleton carries both.
struct DynamicMesh {
  std::string mesh;
  std::vector<std::uint32_t> particleOf;  // per vertex of the mesh
  std::vector<glm::vec3> particles;       // rest positions (as the mesh holds them: settled)
  std::vector<glm::vec3> shapeOffsets;    // per particle: the shape its pull aims at, less its rest (empty: none)
  std::vector<bool> isStatic;             // per particle
  std::vector<physics::Spring> springs;
  physics::MassSpringParameters parameters;
};

struct MotionModel {
  FaceFiles face;
  std::vector<DynamicMesh> dynamics;
  std::shared_ptr<const body::Rig> rig;   // the body's skeleton and skin weights
  std::map<std::string, std::filesystem::path> phonemeMaps;     // language → phoneme-to-viseme map
  std::map<std::string, std::filesystem::path> recognizerPhonemeMaps;  // language → the same for a recogniser's phones
  std::map<std::string, std::filesystem::path> visemeClassifiers;      // language → frame classifier of recorded speech
  std::map<std::string, std::filesystem::path> behaviourRules;  // language → behaviour recommendation rules
  std::map<std::string, speech::ReadingFiles> readings;         // language → how its script is read (hanzi → pinyin)
  std::filesystem::path jointMaps;        // how captured skeletons map onto the rig's biped
  std::filesystem::path bipedTemplate;    // the template the rig was fitted from, for refitting
};

struct RenderModel {
  // Regions painted with their own material, e.g. the inside of the mouth. Ids into regions of
  // this part's geometry model.
  std::vector<std::string> paintedRegions;
};

struct Part {
  std::string name;
  PartKind kind = PartKind::Body;
  GeometryModel geometry;
  MotionModel motion;
  RenderModel render;
};

struct Avatar {
  std::string name;
  std::filesystem::path description;   // the XML file it was loaded from
  std::string units = "metre";
  float metresPerUnit = 1.0f;
  std::vector<Part> parts;
  std::vector<Material> materials;

  const Part* findPart(const std::string& name) const;
  const MeshInstance* findMesh(const std::string& id) const;
  // Meshes are numbered in the order frames list them: parts, then their meshes.
  std::optional<std::size_t> meshIndex(const std::string& id) const;
  const MeshInstance* meshAt(std::size_t index) const;
  const Region* findRegion(const std::string& id) const;
  const Landmark* findLandmark(const std::string& name) const;
  const Material* findMaterial(const std::string& id) const;
  // The rig of the body part, if the description has a <skeleton>.
  const body::Rig* rig() const;
  std::filesystem::path jointMaps() const;
  // The phoneme → viseme map for a language, from the part that has one; empty if none.
  std::filesystem::path phonemeMap(const std::string& language) const;
  std::map<std::string, std::filesystem::path> phonemeMaps() const;
  // The map of a recogniser's phones (ARPAbet for English) to visemes, for recorded speech; empty
  // when the description gives none.
  std::filesystem::path recognizerPhonemeMap(const std::string& language) const;
  // The frame classifier that lip-syncs a recording without its transcript; empty when none.
  std::filesystem::path visemeClassifier(const std::string& language) const;
  std::map<std::string, std::filesystem::path> behaviourRules() const;
  std::map<std::string, speech::ReadingFiles> readings() const;

  geometry::Aabb bounds() const;
  std::size_t vertexCount() const;
  std::size_t triangleCount() const;
};

}  // namespace avatara::model
