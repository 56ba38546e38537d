// avatara info: what an avatar is made of, for people (text) and programs (--json).
#include <cstdio>
#include <iostream>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "apps/avatara/command_line.h"
#include "runtime/body/rig.h"

namespace avatara::cli {

namespace {

const std::vector<FlagSpec> kFlags = {
    {"avatar", "FILE", "avatar description (XML)"},
    {"json", "", "print JSON instead of text"},
};

QJsonArray toJson(const glm::vec3& v) { return QJsonArray{double(v.x), double(v.y), double(v.z)}; }
QString q(const std::string& s) { return QString::fromStdString(s); }

QJsonObject describe(const model::Avatar& avatar) {
  QJsonObject root;
  root["name"] = q(avatar.name);
  root["description"] = q(avatar.description.string());
  root["units"] = q(avatar.units);
  root["metresPerUnit"] = double(avatar.metresPerUnit);
  const geometry::Aabb box = avatar.bounds();
  root["bounds"] = QJsonObject{{"min", toJson(box.min)}, {"max", toJson(box.max)}, {"size", toJson(box.size())}};
  root["vertices"] = qint64(avatar.vertexCount());
  root["triangles"] = qint64(avatar.triangleCount());

  QJsonArray parts;
  QJsonArray landmarks;
  for (const model::Part& part : avatar.parts) {
    QJsonArray meshes;
    for (const model::MeshInstance& m : part.geometry.meshes) {
      meshes.append(QJsonObject{{"id", q(m.id)},
                                {"object", q(m.mesh.name)},
                                {"source", q(m.source.string())},
                                {"vertices", qint64(m.mesh.vertexCount())},
                                {"triangles", qint64(m.mesh.triangleCount())},
                                {"sourceFaces", qint64(m.mesh.sourceFaceCount)},
                                {"material", q(m.material)}});
    }
    QJsonArray regions;
    for (const model::Region& r : part.geometry.regions) {
      QJsonObject region{{"id", q(r.id)}, {"mesh", q(r.mesh)}, {"vertices", qint64(r.vertices.size())}};
      if (!r.material.empty()) region["material"] = q(r.material);
      regions.append(region);
    }
    for (const model::Landmark& l : part.geometry.landmarks) {
      QJsonObject landmark{{"name", q(l.name)}, {"part", q(part.name)}, {"position", toJson(l.position)}};
      if (!l.mesh.empty()) landmark["mesh"] = q(l.mesh);
      if (l.vertex) landmark["vertex"] = qint64(*l.vertex);
      landmarks.append(landmark);
    }
    parts.append(QJsonObject{{"name", q(part.name)},
                             {"kind", model::toString(part.kind)},
                             {"meshes", meshes},
                             {"regions", regions}});
  }
  root["parts"] = parts;
  root["landmarks"] = landmarks;
  QJsonArray materials;
  for (const model::Material& m : avatar.materials)
    materials.append(QJsonObject{{"id", q(m.id)}, {"diffuse", toJson(m.diffuse)},
                                 {"textured", !m.diffuseMap.empty()}});
  root["materials"] = materials;
  if (const body::Rig* rig = avatar.rig()) {
    QJsonObject markers;
    for (const auto& [name, p] : rig->markers) markers[q(name)] = toJson(p);
    std::size_t perCount[body::kMaxInfluences] = {};
    for (std::size_t k = 0; k < body::kMaxInfluences; ++k) perCount[k] = rig->weights.batches[k].vertices.size();
    root["skeleton"] = QJsonObject{{"mesh", q(rig->mesh)},
                                   {"joints", qint64(rig->skeleton.size())},
                                   {"envelopes", qint64(rig->envelopes.size())},
                                   {"verticesByInfluenceCount", QJsonArray{qint64(perCount[0]), qint64(perCount[1]),
                                                                           qint64(perCount[2]), qint64(perCount[3])}},
                                   {"markers", markers}};
  }
  return root;
}

std::string vec(const glm::vec3& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.4f, %.4f, %.4f)", double(v.x), double(v.y), double(v.z));
  return buffer;
}

void printText(const model::Avatar& avatar) {
  if (const body::Rig* rig = avatar.rig()) {
    std::cout << "skeleton   " << rig->skeleton.size() << " joints on mesh " << rig->mesh << ", " << rig->envelopes.size()
              << " envelopes, " << rig->markers.size() << " markers\n";
    for (const auto& [name, p] : rig->markers) std::cout << "  marker   " << name << " " << vec(p) << "\n";
  }
  const geometry::Aabb box = avatar.bounds();
  std::cout << "avatar     " << avatar.name << "  (" << avatar.description.string() << ")\n"
            << "units      " << avatar.units << "\n"
            << "bounds     min " << vec(box.min) << "  max " << vec(box.max) << "  size " << vec(box.size()) << "\n"
            << "total      " << avatar.vertexCount() << " vertices, " << avatar.triangleCount() << " triangles\n";
  for (const model::Part& part : avatar.parts) {
    std::cout << "part       " << part.name << " (" << model::toString(part.kind) << ")\n";
    for (const model::MeshInstance& m : part.geometry.meshes)
      std::cout << "  mesh     " << m.id << ": '" << m.mesh.name << "' " << m.mesh.vertexCount() << " vertices, "
                << m.mesh.triangleCount() << " triangles (" << m.mesh.sourceFaceCount << " faces in the file), material "
                << (m.material.empty() ? "-" : m.material) << "\n";
    for (const model::Region& r : part.geometry.regions)
      std::cout << "  region   " << r.id << ": " << r.vertices.size() << " vertices of " << r.mesh
                << (r.material.empty() ? "" : ", painted " + r.material) << "\n";
    for (const model::Landmark& l : part.geometry.landmarks)
      std::cout << "  landmark " << l.name << " " << vec(l.position)
                << (l.vertex ? "  vertex " + std::to_string(*l.vertex) + " of " + l.mesh : "") << "\n";
  }
}

}  // namespace

int runInfo(const std::vector<std::string>& args) {
  auto flags = Flags::parse(args, kFlags);
  if (!flags) return usageError("info", flags.error().message);
  if (flags->wantsHelp()) {
    std::cout << usage("avatara info --avatar FILE [--json]",
                       "Loads an avatar description and prints its parts, meshes (vertex and triangle counts),\n"
                       "regions, landmarks, materials, units and bounding box.",
                       kFlags);
    return kExitOk;
  }
  const auto file = flags->get("avatar");
  if (!file || file->empty()) return usageError("info", "--avatar FILE is required");
  auto avatar = loadAvatarFile(*file);
  if (!avatar) return fail("info", avatar.error().message);
  if (flags->has("json")) std::cout << QJsonDocument(describe(*avatar)).toJson(QJsonDocument::Indented).toStdString();
  else printText(*avatar);
  return kExitOk;
}

}  // namespace avatara::cli
