#include "runtime/geometry/scarf.h"

#include <algorithm>
#include <array>
#include <string>
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>

#include "runtime/geometry/triangle_bvh.h"

namespace avatara::geometry {

namespace {

constexpr float kPi = 3.14159265358979f;

// Quads of a grid of points, row after row, `columns` to a row; `closed` joins each row's
// last point to its first (the band round the neck).
void addGrid(Mesh& mesh, std::uint32_t first, int rows, int columns, bool closed) {
  const int across = closed ? columns : columns - 1;
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c < across; ++c) {
      const auto at = [&](int row, int column) { return first + std::uint32_t(row * columns + (column % columns)); };
      const std::uint32_t a = at(r, c), b = at(r, c + 1), d = at(r + 1, c), e = at(r + 1, c + 1);
      mesh.triangles.push_back({a, d, b});
      mesh.triangles.push_back({b, d, e});
    }
}

}  // namespace

Result<Scarf> wrapScarf(const Mesh& body, const ScarfStyle& style) {
  if (style.around < 6 || style.rows < 2 || style.columns < 2) return Error{"a scarf needs at least 6 points round, 2 rows and 2 columns"};
  TriangleBvh bvh;
  bvh.build(body.positions, body.triangles);
  const float reach = glm::length(body.bounds().size()) + 1.0f;
  Scarf scarf;
  scarf.mesh.name = "scarf";
  auto add = [&](const glm::vec3& p, float along, std::uint32_t source) {
    scarf.mesh.positions.push_back(p);
    scarf.along.push_back(along);
    scarf.source.push_back(source);
  };

  // The band: at each angle, rays out from the neck's axis to its skin (from inside, so that the
  // shoulders beyond do not catch them) over the band's upper half — below, the neck widens
  // into the shoulders, which a wound scarf rests on rather than follows. The band keeps the
  // widest, stood off, rounded like a rolled scarf.
  const std::uint32_t bandFirst = 0;
  constexpr int kBandRows = 5;
  const auto heightOf = [&](int row) { return style.height * (float(row) / float(kBandRows - 1) - 0.5f); };
  // Off the widest of the neck, in offsets, from the lower edge up: a roll bulging at its middle,
  // its upper edge tucked against the neck so that its inside does not show.
  constexpr float kStandOff[kBandRows] = {0.6f, 1.6f, 2.0f, 1.4f, 0.15f};
  const auto standOff = [&](int row) { return style.offset * kStandOff[row]; };
  std::vector<float> radius(std::size_t(style.around), 0.0f);
  std::vector<std::uint32_t> nearest(std::size_t(style.around));
  for (int k = 0; k < style.around; ++k) {
    const float angle = -2.0f * kPi * float(k) / float(style.around);  // clockwise seen from above: the faces look out
    const glm::vec3 out(std::sin(angle), 0.0f, std::cos(angle));
    for (int row = kBandRows / 2; row < kBandRows; ++row) {
      const glm::vec3 axis = style.neck + glm::vec3(0.0f, heightOf(row), 0.0f);
      const auto hit = bvh.intersect({axis, out}, body.positions);
      if (!hit) return Error{"no neck round the point (" + std::to_string(style.neck.x) + ", " + std::to_string(style.neck.y) + ", " +
                             std::to_string(style.neck.z) + ") to wind a scarf on"};
      if (glm::distance(hit->point, axis) > radius[std::size_t(k)]) {
        radius[std::size_t(k)] = glm::distance(hit->point, axis);
        nearest[std::size_t(k)] = hit->vertex;
      }
    }
  }
  for (int row = 0; row < kBandRows; ++row)
    for (int k = 0; k < style.around; ++k) {
      const float angle = -2.0f * kPi * float(k) / float(style.around);  // clockwise seen from above: the faces look out
      const glm::vec3 out(std::sin(angle), 0.0f, std::cos(angle));
      add(style.neck + glm::vec3(0.0f, heightOf(row), 0.0f) + (radius[std::size_t(k)] + standOff(row)) * out, 0.0f,
          nearest[std::size_t(k)]);
    }
  addGrid(scarf.mesh, bandFirst, kBandRows, style.around, true);

  // The ends: from under the band's lower edge down the chest, found by rays from the front.
  // Each row bridges the hollows across it (the breastbone) at the height of its highest point,
  // and below the chest's most prominent point an end hangs straight down rather than follow
  // the body back in; a little farther off than the band, so the two do not fight where they cross.
  const float top = style.neck.y - 0.25f * style.height;
  const float endOffset = 2.5f * style.offset;
  for (int side = -1; side <= 1; side += 2) {
    const auto first = static_cast<std::uint32_t>(scarf.mesh.positions.size());
    const float centre = style.neck.x + float(side) * style.spread;
    float front = -reach;
    std::uint32_t hanger = 0;
    for (int r = 0; r < style.rows; ++r) {
      const float down = float(r) / float(style.rows - 1);
      const float y = top - style.length * down;
      // A column with no body behind it (beside the neck, above the shoulders' slope) hangs in
      // line with the rest of its row and follows the body vertex its neighbour does.
      std::vector<std::optional<geometry::SurfaceHit>> hits;
      std::optional<std::uint32_t> anyVertex;
      for (int c = 0; c < style.columns; ++c) {
        const float x = centre + (float(c) / float(style.columns - 1) - 0.5f) * style.width;
        hits.push_back(bvh.intersect({{x, y, body.bounds().max.z + 1.0f}, {0.0f, 0.0f, -1.0f}}, body.positions));
        if (hits.back()) front = std::max(front, hits.back()->point.z), anyVertex = hits.back()->vertex;
      }
      if (!anyVertex) return Error{"a scarf's end " + std::to_string(style.length) + " long would hang past the body at height " + std::to_string(y)};
      // An end hangs from the band: every row is carried as its top is (skinned with the
      // chest under it, a strip would fold wherever the arms pull that skin).
      // One body vertex carries the whole end (two would pull it apart).
      if (r == 0) hanger = *anyVertex;
      for (int c = 0; c < style.columns; ++c) {
        const float x = centre + (float(c) / float(style.columns - 1) - 0.5f) * style.width;
        add({x, y, front + endOffset}, down, hanger);
      }
    }
    addGrid(scarf.mesh, first, style.rows, style.columns, false);
  }
  scarf.mesh.sourceFaceCount = scarf.mesh.triangles.size();
  computeVertexNormals(scarf.mesh.positions, scarf.mesh.triangles, scarf.mesh.normals);
  return scarf;
}

}  // namespace avatara::geometry
