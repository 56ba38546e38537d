#include "plugins/assimp/assimp_importer.h"

#include <cmath>
#include <system_error>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/geometric.hpp>

#include "plugins/assimp/source_order.h"
#include "runtime/geometry/weld.h"

namespace avatara::plugins {

namespace {

namespace fs = std::filesystem;

glm::vec3 toGlm(const aiVector3D& v) { return {v.x, v.y, v.z}; }

struct ObjectCorners {
  std::vector<glm::vec3> positions;   // one per face corner, world space
  std::vector<glm::vec2> uvs;         // parallel, or empty when a mesh has none
  std::vector<geometry::Triangle> triangles;  // into the corner arrays
  std::size_t faces = 0;
  bool hasUvs = true;
};

// Quads split along their shorter diagonal (the fold that bends least); larger polygons fan.
void triangulate(const aiFace& face, std::uint32_t base, const std::vector<glm::vec3>& corners,
                 std::vector<geometry::Triangle>& out) {
  const unsigned n = face.mNumIndices;
  auto at = [&](unsigned k) { return base + face.mIndices[k]; };
  if (n == 4) {
    const float d02 = glm::length(corners[at(0)] - corners[at(2)]);
    const float d13 = glm::length(corners[at(1)] - corners[at(3)]);
    if (d02 <= d13) {
      out.push_back({at(0), at(1), at(2)});
      out.push_back({at(0), at(2), at(3)});
    } else {
      out.push_back({at(0), at(1), at(3)});
      out.push_back({at(1), at(2), at(3)});
    }
    return;
  }
  for (unsigned k = 1; k + 1 < n; ++k) out.push_back({at(0), at(k), at(k + 1)});
}

void appendMesh(const aiMesh& mesh, const aiMatrix4x4& toWorld, ObjectCorners& object) {
  // Corner indices of this mesh are offset by what the object already holds.
  const auto base = static_cast<std::uint32_t>(object.positions.size());
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) object.positions.push_back(toGlm(toWorld * mesh.mVertices[v]));
  if (mesh.HasTextureCoords(0)) {
    for (unsigned v = 0; v < mesh.mNumVertices; ++v)
      object.uvs.emplace_back(mesh.mTextureCoords[0][v].x, mesh.mTextureCoords[0][v].y);
  } else {
    object.hasUvs = false;
    object.uvs.resize(object.positions.size(), glm::vec2(0.0f));
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices < 3) continue;  // points and lines have no surface
    ++object.faces;
    triangulate(face, base, object.positions, object.triangles);
  }
}

io::ImportedMesh weldObject(const std::string& name, const ObjectCorners& corners) {
  geometry::Welding welding = geometry::weldByPosition(corners.positions);
  io::ImportedMesh out;
  out.mesh.name = name;
  out.mesh.positions = std::move(welding.positions);
  out.mesh.sourceFaceCount = corners.faces;
  out.mesh.triangles.reserve(corners.triangles.size());
  if (corners.hasUvs) out.mesh.cornerUvs.reserve(3 * corners.triangles.size());
  for (const geometry::Triangle& t : corners.triangles) {
    const geometry::Triangle welded{welding.vertexOf[t[0]], welding.vertexOf[t[1]], welding.vertexOf[t[2]]};
    // A triangle that welding collapses (two corners on one position) has no area.
    if (welded[0] == welded[1] || welded[1] == welded[2] || welded[0] == welded[2]) continue;
    out.mesh.triangles.push_back(welded);
    if (corners.hasUvs)
      for (std::uint32_t c : t) out.mesh.cornerUvs.push_back(corners.uvs[c]);
  }
  geometry::computeVertexNormals(out.mesh.positions, out.mesh.triangles, out.mesh.normals);
  return out;
}

void collectObjects(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                    io::ImportedScene& out) {
  const aiMatrix4x4 toWorld = parent * node.mTransformation;
  if (node.mNumMeshes > 0) {
    ObjectCorners corners;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) appendMesh(*scene.mMeshes[node.mMeshes[m]], toWorld, corners);
    std::string name = node.mName.length > 0 ? node.mName.C_Str() : scene.mMeshes[node.mMeshes[0]]->mName.C_Str();
    if (name.empty()) name = "object" + std::to_string(out.meshes.size());
    io::ImportedMesh object = weldObject(name, corners);
    const aiMesh& first = *scene.mMeshes[node.mMeshes[0]];
    if (first.mMaterialIndex < scene.mNumMaterials)
      object.material = scene.mMaterials[first.mMaterialIndex]->GetName().C_Str();
    out.meshes.push_back(std::move(object));
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collectObjects(scene, *node.mChildren[c], toWorld, out);
}

model::Material readMaterial(const aiScene& scene, const aiMaterial& source, const fs::path& file) {
  model::Material m;
  m.id = source.GetName().C_Str();
  aiColor3D color;
  if (source.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) m.diffuse = {color.r, color.g, color.b};
  if (source.Get(AI_MATKEY_COLOR_SPECULAR, color) == AI_SUCCESS) m.specular = {color.r, color.g, color.b};
  float shininess = 0.0f;
  // Exporters disagree on the scale of shininess; keep a plausible Blinn–Phong exponent.
  if (source.Get(AI_MATKEY_SHININESS, shininess) == AI_SUCCESS && shininess > 0.0f)
    m.shininess = std::clamp(shininess, 1.0f, 256.0f);

  aiString path;
  if (source.GetTexture(aiTextureType_DIFFUSE, 0, &path) != AI_SUCCESS) return m;
  m.diffuseMap.name = path.C_Str();
  if (const aiTexture* embedded = scene.GetEmbeddedTexture(path.C_Str())) {
    // mHeight == 0 means the texel array holds a compressed file of mWidth bytes. Raw texel
    // arrays are rare and left out: the renderer reads encoded images only.
    if (embedded->mHeight == 0) {
      const auto* bytes = reinterpret_cast<const std::uint8_t*>(embedded->pcData);
      m.diffuseMap.encoded.assign(bytes, bytes + embedded->mWidth);
      m.diffuseMap.formatHint = embedded->achFormatHint;
    }
    return m;
  }
  std::error_code ec;
  const fs::path candidate = file.parent_path() / fs::path(path.C_Str()).relative_path();
  if (fs::is_regular_file(candidate, ec)) m.diffuseMap.file = candidate;
  return m;
}

}  // namespace

Result<io::ImportedScene> AssimpImporter::read(const fs::path& file) const {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return errorAt(file.string(), "no such file");

  Assimp::Importer importer;
  // Points and lines are dropped; validation turns corrupt files into errors, not crashes.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Collada nodes carry an id and a human name; objects are known by the name an artist gave.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_ValidateDataStructure | aiProcess_SortByPType);
  if (!scene) return errorAt(file.string(), std::string("cannot import: ") + importer.GetErrorString());
  if (!scene->mRootNode || scene->mNumMeshes == 0 || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    return errorAt(file.string(), "holds no mesh");

  io::ImportedScene out;
  out.file = file;
  collectObjects(*scene, *scene->mRootNode, aiMatrix4x4(), out);
  // Vertex ids in the file's own order where the format makes it plain (OBJ, Collada).
  for (io::ImportedMesh& m : out.meshes) reorderToSource(m.mesh, readSourcePositions(file, m.mesh.name));
  for (unsigned i = 0; i < scene->mNumMaterials; ++i)
    out.materials.push_back(readMaterial(*scene, *scene->mMaterials[i], file));
  for (const io::ImportedMesh& m : out.meshes) {
    if (m.mesh.triangles.empty()) return errorAt(file.string(), "object '" + m.mesh.name + "' has no faces");
    if (std::string problem = geometry::validate(m.mesh); !problem.empty())
      return errorAt(file.string(), "object '" + m.mesh.name + "': " + problem);
  }
  return out;
}

}  // namespace avatara::plugins
