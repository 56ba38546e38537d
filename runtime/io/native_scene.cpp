#include "runtime/io/native_scene.h"

#include <cstring>
#include <type_traits>

#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"

namespace avatara::io {

namespace {

constexpr char kMagic[8] = {'A', 'V', 'T', 'M', 'E', 'S', 'H', '\n'};
constexpr std::uint32_t kVersion = 1;

class Writer {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&value);
    out_.append(p, sizeof(T));
  }
  void put(const std::string& text) {
    put(std::uint32_t(text.size()));
    out_ += text;
  }
  template <class T>
  void array(const std::vector<T>& values) {
    put(std::uint32_t(values.size()));
    out_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& bytes, std::string file) : bytes_(bytes), file_(std::move(file)) {}
  template <class T>
  Status get(T& value, const char* what) {
    if (bytes_.size() - at_ < sizeof(T)) return damaged(what);
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return success();
  }
  Status get(std::string& text, const char* what) {
    std::uint32_t size = 0;
    AVATARA_CHECK(get(size, what));
    if (bytes_.size() - at_ < size) return damaged(what);
    text.assign(bytes_.data() + at_, size);
    at_ += size;
    return success();
  }
  template <class T>
  Status array(std::vector<T>& values, const char* what) {
    std::uint32_t count = 0;
    AVATARA_CHECK(get(count, what));
    if ((bytes_.size() - at_) / sizeof(T) < count) return damaged(what);
    values.resize(count);
    std::memcpy(values.data(), bytes_.data() + at_, std::size_t(count) * sizeof(T));
    at_ += std::size_t(count) * sizeof(T);
    return success();
  }
  bool atEnd() const { return at_ == bytes_.size(); }
  Error damaged(const char* what) const {
    return errorAt(file_, std::string("is damaged: it ends inside ") + what + " (byte " + std::to_string(at_) + ")");
  }

 private:
  const std::string& bytes_;
  std::string file_;
  std::size_t at_ = 0;
};

}  // namespace

bool isNativeScene(const std::filesystem::path& file) { return file.extension() == kNativeSceneExtension; }

Result<std::string> encodeNativeScene(const ImportedScene& scene) {
  Writer w;
  for (char c : kMagic) w.put(c);
  w.put(kVersion);
  w.put(std::uint32_t(scene.meshes.size()));
  for (const ImportedMesh& m : scene.meshes) {
    w.put(m.mesh.name);
    w.put(m.material);
    w.put(std::uint64_t(m.mesh.sourceFaceCount));
    w.array(m.mesh.positions);
    w.array(m.mesh.normals);
    w.array(m.mesh.triangles);
    w.array(m.mesh.cornerUvs);
  }
  w.put(std::uint32_t(scene.materials.size()));
  for (const model::Material& m : scene.materials) {
    w.put(m.id);
    w.put(m.diffuse), w.put(m.specular);
    w.put(m.shininess), w.put(m.wrap), w.put(m.occlusion), w.put(m.hue), w.put(m.saturation);
    w.put(m.diffuseMap.name);
    std::string format = m.diffuseMap.formatHint;
    std::vector<std::uint8_t> encoded = m.diffuseMap.encoded;
    if (encoded.empty() && !m.diffuseMap.file.empty()) {
      AVATARA_TRY(bytes, readFileBounded(m.diffuseMap.file, limits::kMaxTextureBytes, "a texture"));
      encoded.assign(bytes.begin(), bytes.end());
      if (format.empty()) format = m.diffuseMap.file.extension().string().substr(std::min<std::size_t>(1, m.diffuseMap.file.extension().string().size()));
    }
    w.put(format);
    w.array(encoded);
  }
  return w.take();
}

Result<ImportedScene> decodeNativeScene(const std::string& bytes, const std::filesystem::path& file) {
  Reader r(bytes, file.string());
  char magic[8] = {};
  for (char& c : magic) AVATARA_CHECK(r.get(c, "the header"));
  if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) return errorAt(file.string(), "is not an Avatara mesh file (.amesh)");
  std::uint32_t version = 0;
  AVATARA_CHECK(r.get(version, "the header"));
  if (version > kVersion)
    return errorAt(file.string(), "is an Avatara mesh file of version " + std::to_string(version) + "; this Avatara reads up to " +
                                      std::to_string(kVersion));
  ImportedScene scene;
  scene.file = file;
  std::uint32_t meshes = 0;
  AVATARA_CHECK(r.get(meshes, "the mesh count"));
  for (std::uint32_t i = 0; i < meshes; ++i) {
    ImportedMesh m;
    std::uint64_t faces = 0;
    AVATARA_CHECK(r.get(m.mesh.name, "a mesh's name"));
    AVATARA_CHECK(r.get(m.material, "a mesh's material"));
    AVATARA_CHECK(r.get(faces, "a mesh's face count"));
    m.mesh.sourceFaceCount = std::size_t(faces);
    AVATARA_CHECK(r.array(m.mesh.positions, "a mesh's positions"));
    AVATARA_CHECK(r.array(m.mesh.normals, "a mesh's normals"));
    AVATARA_CHECK(r.array(m.mesh.triangles, "a mesh's triangles"));
    AVATARA_CHECK(r.array(m.mesh.cornerUvs, "a mesh's texture coordinates"));
    if (std::string problem = geometry::validate(m.mesh); !problem.empty())
      return errorAt(file.string(), "mesh '" + m.mesh.name + "': " + problem);
    if (m.mesh.normals.size() != m.mesh.positions.size())
      return errorAt(file.string(), "mesh '" + m.mesh.name + "' has " + std::to_string(m.mesh.normals.size()) + " normals for " +
                                        std::to_string(m.mesh.positions.size()) + " positions");
    if (!m.mesh.cornerUvs.empty() && m.mesh.cornerUvs.size() != 3 * m.mesh.triangles.size())
      return errorAt(file.string(), "mesh '" + m.mesh.name + "' has texture coordinates for some corners only");
    scene.meshes.push_back(std::move(m));
  }
  std::uint32_t materials = 0;
  AVATARA_CHECK(r.get(materials, "the material count"));
  for (std::uint32_t i = 0; i < materials; ++i) {
    model::Material m;
    AVATARA_CHECK(r.get(m.id, "a material's name"));
    AVATARA_CHECK(r.get(m.diffuse, "a material"));
    AVATARA_CHECK(r.get(m.specular, "a material"));
    AVATARA_CHECK(r.get(m.shininess, "a material"));
    AVATARA_CHECK(r.get(m.wrap, "a material"));
    AVATARA_CHECK(r.get(m.occlusion, "a material"));
    AVATARA_CHECK(r.get(m.hue, "a material"));
    AVATARA_CHECK(r.get(m.saturation, "a material"));
    AVATARA_CHECK(r.get(m.diffuseMap.name, "a texture's name"));
    AVATARA_CHECK(r.get(m.diffuseMap.formatHint, "a texture's format"));
    AVATARA_CHECK(r.array(m.diffuseMap.encoded, "a texture"));
    scene.materials.push_back(std::move(m));
  }
  if (!r.atEnd()) return errorAt(file.string(), "has bytes after its last material");
  return scene;
}

Result<ImportedScene> readNativeScene(const std::filesystem::path& file) {
  AVATARA_TRY(bytes, readFileBounded(file, limits::kMaxMeshBytes, "an Avatara mesh file"));
  return decodeNativeScene(bytes, file);
}

}  // namespace avatara::io
