#include "runtime/model/avatar_report.h"

#include <algorithm>

#include <cstdio>

#include <optional>

#include "runtime/body/rig.h"
#include "runtime/face/muscle_layout.h"
#include "runtime/core/json_writer.h"
#include "runtime/model/avatar.h"

namespace avatara::model {

namespace {

void vec3(JsonWriter& json, const glm::vec3& v) {
  json.beginArray().value(v.x).value(v.y).value(v.z).endArray();
}

std::string text(const glm::vec3& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.4f, %.4f, %.4f)", double(v.x), double(v.y), double(v.z));
  return buffer;
}

// What deforms a part: its muscle face (counted from the layout, partners mirrored as the face
// model builds them) and the skin its body's rig moves.
struct Deformers {
  std::optional<face::MuscleLayout> face;
  std::string faceError;
  const body::Rig* skin = nullptr;
};

Deformers deformersOf(const Avatar& avatar, const Part& part) {
  Deformers d;
  if (!part.motion.face.empty()) {
    auto layout = face::loadMuscleLayout(part.motion.face.muscles);
    if (layout) {
      face::mirrorPartners(*layout);
      d.face = std::move(*layout);
    } else {
      d.faceError = layout.error().message;
    }
  }
  if (const body::Rig* rig = avatar.rig())
    for (const MeshInstance& m : part.geometry.meshes)
      if (m.id == rig->mesh) d.skin = rig;
  return d;
}

}  // namespace

std::string avatarReportJson(const Avatar& avatar) {
  JsonWriter json;
  json.beginObject();
  json.key("name").value(avatar.name).key("description").value(avatar.description.string()).key("units").value(avatar.units);
  json.key("metresPerUnit").value(avatar.metresPerUnit);
  const geometry::Aabb box = avatar.bounds();
  json.key("bounds").beginObject();
  json.key("min");
  vec3(json, box.min);
  json.key("max");
  vec3(json, box.max);
  json.key("size");
  vec3(json, box.size());
  json.endObject();
  json.key("vertices").value(avatar.vertexCount()).key("triangles").value(avatar.triangleCount());
  json.key("parts").beginArray();
  for (const Part& part : avatar.parts) {
    json.beginObject().key("name").value(part.name).key("kind").value(toString(part.kind));
    json.key("meshes").beginArray();
    for (const MeshInstance& m : part.geometry.meshes)
      json.beginObject().key("id").value(m.id).key("object").value(m.mesh.name).key("source").value(m.source.string())
          .key("vertices").value(m.mesh.vertexCount()).key("triangles").value(m.mesh.triangleCount())
          .key("sourceFaces").value(m.mesh.sourceFaceCount).key("material").value(m.material).endObject();
    json.endArray().key("regions").beginArray();
    for (const Region& r : part.geometry.regions) {
      json.beginObject().key("id").value(r.id).key("mesh").value(r.mesh).key("vertices").value(r.vertices.size());
      if (!r.material.empty()) json.key("material").value(r.material);
      json.endObject();
    }
    json.endArray().key("deformers").beginArray();
    const Deformers d = deformersOf(avatar, part);
    if (d.face) {
      const std::size_t channels = d.face->linear.size() + d.face->sphincters.size() + d.face->rotators.size();
      json.beginObject().key("kind").value("muscles").key("mesh").value(d.face->mesh).key("channels").value(channels);
      json.key("linear").value(d.face->linear.size()).key("sphincters").value(d.face->sphincters.size());
      json.key("rotators").value(d.face->rotators.size()).key("layout").value(part.motion.face.muscles.string());
      json.key("actionUnits").value(part.motion.face.actionUnits.string()).key("expressions").value(part.motion.face.expressions.string());
      json.key("visemes").value(part.motion.face.visemes.string()).endObject();
    } else if (!d.faceError.empty()) {
      json.beginObject().key("kind").value("muscles").key("error").value(d.faceError).endObject();
    }
    if (d.skin)
      json.beginObject().key("kind").value("skin").key("mesh").value(d.skin->mesh).key("joints").value(d.skin->skeleton.size()).endObject();
    for (const DynamicMesh& m : part.motion.dynamics) {
      const auto fixed = std::count(m.isStatic.begin(), m.isStatic.end(), true);
      json.beginObject().key("kind").value("mass-spring").key("mesh").value(m.mesh).key("particles").value(m.particles.size());
      json.key("static").value(std::size_t(fixed)).key("springs").value(m.springs.size()).endObject();
    }
    json.endArray().key("speech").beginObject();
    const auto files = [&](const char* name, const std::map<std::string, std::filesystem::path>& byLanguage) {
      json.key(name).beginObject();
      for (const auto& [language, file] : byLanguage) json.key(language).value(file.string());
      json.endObject();
    };
    files("phonemeMaps", part.motion.phonemeMaps);
    files("behaviourRules", part.motion.behaviourRules);
    json.key("readings").beginObject();
    for (const auto& [language, r] : part.motion.readings) {
      json.key(language).beginObject().key("readings").value(r.readings.string());
      if (!r.words.empty()) json.key("words").value(r.words.string());
      json.endObject();
    }
    json.endObject().endObject();
    json.endObject();
  }
  json.endArray().key("landmarks").beginArray();
  for (const Part& part : avatar.parts)
    for (const Landmark& l : part.geometry.landmarks) {
      json.beginObject().key("name").value(l.name).key("part").value(part.name).key("position");
      vec3(json, l.position);
      if (!l.mesh.empty()) json.key("mesh").value(l.mesh);
      if (l.vertex) json.key("vertex").value(std::size_t(*l.vertex));
      json.endObject();
    }
  json.endArray().key("materials").beginArray();
  for (const Material& m : avatar.materials) {
    json.beginObject().key("id").value(m.id).key("diffuse");
    vec3(json, m.diffuse);
    json.key("textured").value(!m.diffuseMap.empty()).endObject();
  }
  json.endArray();
  if (const body::Rig* rig = avatar.rig()) {
    json.key("skeleton").beginObject().key("mesh").value(rig->mesh).key("joints").value(rig->skeleton.size());
    json.key("envelopes").value(rig->envelopes.size()).key("verticesByInfluenceCount").beginArray();
    for (std::size_t k = 0; k < body::kMaxInfluences; ++k) json.value(rig->weights.batches[k].vertices.size());
    json.endArray().key("markers").beginObject();
    for (const auto& [name, p] : rig->markers) {
      json.key(name);
      vec3(json, p);
    }
    json.endObject().endObject();
  }
  json.endObject();
  return json.text();
}

std::string avatarReportText(const Avatar& avatar) {
  std::string out;
  const geometry::Aabb box = avatar.bounds();
  out += "avatar     " + avatar.name + "  (" + avatar.description.string() + ")\n";
  out += "units      " + avatar.units + "\n";
  out += "bounds     min " + text(box.min) + "  max " + text(box.max) + "  size " + text(box.size()) + "\n";
  out += "total      " + std::to_string(avatar.vertexCount()) + " vertices, " + std::to_string(avatar.triangleCount()) + " triangles\n";
  for (const Part& part : avatar.parts) {
    out += "part       " + part.name + " (" + toString(part.kind) + ")\n";
    for (const MeshInstance& m : part.geometry.meshes)
      out += "  mesh     " + m.id + ": '" + m.mesh.name + "' " + std::to_string(m.mesh.vertexCount()) + " vertices, " +
             std::to_string(m.mesh.triangleCount()) + " triangles (" + std::to_string(m.mesh.sourceFaceCount) +
             " faces in the file), material " + (m.material.empty() ? "-" : m.material) + "\n";
    for (const Region& r : part.geometry.regions)
      out += "  region   " + r.id + ": " + std::to_string(r.vertices.size()) + " vertices of " + r.mesh +
             (r.material.empty() ? "" : ", painted " + r.material) + "\n";
    for (const Landmark& l : part.geometry.landmarks)
      out += "  landmark " + l.name + " " + text(l.position) +
             (l.vertex ? "  vertex " + std::to_string(*l.vertex) + " of " + l.mesh : "") + "\n";
    const Deformers d = deformersOf(avatar, part);
    if (d.face)
      out += "  muscles  " + std::to_string(d.face->linear.size() + d.face->sphincters.size() + d.face->rotators.size()) +
             " channels on " + d.face->mesh + ": " + std::to_string(d.face->linear.size()) + " linear, " +
             std::to_string(d.face->sphincters.size()) + " sphincter, " + std::to_string(d.face->rotators.size()) + " rotators\n";
    else if (!d.faceError.empty())
      out += "  muscles  cannot be read: " + d.faceError + "\n";
    if (d.skin) out += "  skin     " + d.skin->mesh + ", " + std::to_string(d.skin->skeleton.size()) + " joints\n";
    for (const DynamicMesh& m : part.motion.dynamics)
      out += "  physics  " + m.mesh + ": " + std::to_string(m.particles.size()) + " particles (" +
             std::to_string(std::count(m.isStatic.begin(), m.isStatic.end(), true)) + " static), " + std::to_string(m.springs.size()) +
             " springs\n";
    for (const auto& [language, file] : part.motion.phonemeMaps) out += "  speech   " + language + " phonemes " + file.string() + "\n";
    for (const auto& [language, file] : part.motion.behaviourRules) out += "  speech   " + language + " rules " + file.string() + "\n";
    for (const auto& [language, r] : part.motion.readings)
      out += "  speech   " + language + " reading " + r.readings.string() + (r.words.empty() ? "" : ", words " + r.words.string()) + "\n";
  }
  if (const body::Rig* rig = avatar.rig()) {
    out += "skeleton   " + std::to_string(rig->skeleton.size()) + " joints on mesh " + rig->mesh + ", " +
           std::to_string(rig->envelopes.size()) + " envelopes, " + std::to_string(rig->markers.size()) + " markers\n";
    for (const auto& [name, p] : rig->markers) out += "  marker   " + name + " " + text(p) + "\n";
  }
  for (const Material& m : avatar.materials)
    out += "material   " + m.id + ": diffuse " + text(m.diffuse) + (m.diffuseMap.empty() ? "" : ", texture " + (m.diffuseMap.file.empty() ? m.diffuseMap.name + " (embedded)" : m.diffuseMap.file.string())) + "\n";
  return out;
}

}  // namespace avatara::model
