#include "plugins/assimp/source_order.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <pugixml.hpp>
#include <zip.h>

namespace avatara::plugins {

namespace {

namespace fs = std::filesystem;

std::string lowerExtension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

std::vector<float> parseFloats(std::string_view text) {
  std::vector<float> out;
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p >= end) break;
    float value = 0.0f;
    auto [next, ec] = std::from_chars(p, end, value);
    if (ec != std::errc() || !std::isfinite(value)) return {};
    out.push_back(value);
    p = next;
  }
  return out;
}

// OBJ: every "v" line, in order; an object's vertices are a subset, ordered the same way.
std::vector<glm::vec3> objPositions(const fs::path& file) {
  std::ifstream in(file);
  std::vector<glm::vec3> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 2 || line[0] != 'v' || !std::isspace(static_cast<unsigned char>(line[1]))) continue;
    const auto values = parseFloats(std::string_view(line).substr(2));
    if (values.size() < 3) return {};
    out.emplace_back(values[0], values[1], values[2]);
  }
  return out;
}

std::string readZipEntry(const fs::path& archive, const std::string& suffix) {
  int error = 0;
  zip_t* zip = zip_open(archive.c_str(), ZIP_RDONLY, &error);
  if (!zip) return {};
  std::string content;
  const zip_int64_t count = zip_get_num_entries(zip, 0);
  for (zip_int64_t i = 0; i < count && content.empty(); ++i) {
    zip_stat_t stat;
    if (zip_stat_index(zip, zip_uint64_t(i), 0, &stat) != 0 || !(stat.valid & ZIP_STAT_NAME)) continue;
    const std::string name = stat.name;
    if (name.size() < suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    if (!(stat.valid & ZIP_STAT_SIZE) || stat.size > (zip_uint64_t(1) << 30)) break;
    zip_file_t* entry = zip_fopen_index(zip, zip_uint64_t(i), 0);
    if (!entry) break;
    content.resize(stat.size);
    if (zip_fread(entry, content.data(), stat.size) != zip_int64_t(stat.size)) content.clear();
    zip_fclose(entry);
  }
  zip_close(zip);
  return content;
}

glm::mat4 nodeMatrix(const pugi::xml_node& node) {
  glm::mat4 m(1.0f);
  if (auto matrix = node.child("matrix")) {
    const auto v = parseFloats(matrix.text().get());
    if (v.size() == 16)
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m[c][r] = v[std::size_t(r * 4 + c)];  // Collada is row-major
  }
  return m;
}

// Collada: the node named `object` (by name, else id) → its geometry → the source its
// <vertices> POSITION input names, transformed by the node chain (matrices only).
std::vector<glm::vec3> colladaPositions(const std::string& text, const std::string& object) {
  pugi::xml_document doc;
  if (!doc.load_buffer(text.data(), text.size())) return {};
  pugi::xml_node node;
  for (const auto& found : doc.select_nodes("//node")) {
    const pugi::xml_node n = found.node();
    if (object == n.attribute("name").value() || object == n.attribute("id").value()) node = n;
  }
  if (!node || !node.child("instance_geometry")) return {};
  glm::mat4 toWorld(1.0f);
  for (pugi::xml_node n = node; n && std::string_view(n.name()) == "node"; n = n.parent()) toWorld = nodeMatrix(n) * toWorld;

  const std::string geometryId = std::string(node.child("instance_geometry").attribute("url").value()).substr(1);
  pugi::xml_node mesh;
  for (const auto& g : doc.select_nodes("//geometry"))
    if (geometryId == g.node().attribute("id").value()) mesh = g.node().child("mesh");
  if (!mesh) return {};
  std::string sourceId;
  for (pugi::xml_node input : mesh.child("vertices").children("input"))
    if (std::string_view(input.attribute("semantic").value()) == "POSITION") sourceId = std::string(input.attribute("source").value()).substr(1);
  for (pugi::xml_node source : mesh.children("source")) {
    if (sourceId != source.attribute("id").value()) continue;
    const auto values = parseFloats(source.child("float_array").text().get());
    std::vector<glm::vec3> out;
    for (std::size_t i = 0; i + 2 < values.size(); i += 3)
      out.emplace_back(toWorld * glm::vec4(values[i], values[i + 1], values[i + 2], 1.0f));
    return out;
  }
  return {};
}

struct CellKey {
  long long x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    return std::size_t(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
  }
};

}  // namespace

std::vector<glm::vec3> readSourcePositions(const fs::path& file, const std::string& object) {
  const std::string ext = lowerExtension(file);
  if (ext == ".obj") return objPositions(file);
  if (ext == ".dae") {
    std::ifstream in(file, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return colladaPositions(buffer.str(), object);
  }
  if (ext == ".zae") return colladaPositions(readZipEntry(file, ".dae"), object);
  return {};
}

std::size_t reorderToSource(geometry::Mesh& mesh, const std::vector<glm::vec3>& source) {
  if (source.empty() || mesh.positions.empty()) return 0;
  // Cells a little larger than any difference two float parsers make on the same text.
  const geometry::Aabb box = geometry::Aabb::of(source);
  const float cell = std::max(glm::length(box.size()) * 1e-6f, 1e-7f);
  auto keyOf = [&](const glm::vec3& p) {
    return CellKey{std::llround(p.x / cell), std::llround(p.y / cell), std::llround(p.z / cell)};
  };
  std::unordered_map<CellKey, std::vector<std::uint32_t>, CellHash> grid;
  for (std::size_t i = 0; i < source.size(); ++i) grid[keyOf(source[i])].push_back(std::uint32_t(i));

  constexpr std::uint32_t kUnmatched = ~0u;
  std::vector<std::uint32_t> place(mesh.positions.size(), kUnmatched);
  std::vector<bool> taken(source.size(), false);
  std::size_t matched = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const CellKey k = keyOf(mesh.positions[v]);
    float best = 2.0f * cell;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({k.x + dx, k.y + dy, k.z + dz});
          if (it == grid.end()) continue;
          for (std::uint32_t s : it->second) {
            const float d = glm::length(source[s] - mesh.positions[v]);
            if (!taken[s] && d < best) {
              best = d;
              place[v] = s;
            }
          }
        }
    if (place[v] != kUnmatched) {
      taken[place[v]] = true;
      ++matched;
    }
  }
  // New order: matched vertices by their place in the file, then the rest as they were.
  std::vector<std::uint32_t> order(mesh.positions.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return place[a] < place[b]; });
  std::vector<std::uint32_t> newIndex(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) newIndex[order[i]] = std::uint32_t(i);
  std::vector<glm::vec3> positions(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) positions[i] = mesh.positions[order[i]];
  mesh.positions = std::move(positions);
  for (auto& t : mesh.triangles)
    for (auto& v : t) v = newIndex[v];
  geometry::computeVertexNormals(mesh.positions, mesh.triangles, mesh.normals);
  return matched;
}

}  // namespace avatara::plugins
