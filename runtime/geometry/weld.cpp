#include "runtime/geometry/weld.h"

#include <bit>
#include <unordered_map>

namespace avatara::geometry {

namespace {

struct PositionKey {
  std::uint32_t x, y, z;
  bool operator==(const PositionKey&) const = default;
};

// -0.0 and +0.0 are the same place; everything else compares by bits.
std::uint32_t bitsOf(float f) { return f == 0.0f ? 0u : std::bit_cast<std::uint32_t>(f); }

struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
    h ^= (h >> 29) + k.y * 0xBF58476D1CE4E5B9ull;
    h ^= (h >> 31) + k.z * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
};

}  // namespace

Welding weldByPosition(std::span<const glm::vec3> corners) {
  Welding welding;
  welding.vertexOf.resize(corners.size());
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> index;
  index.reserve(corners.size());
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const glm::vec3& p = corners[i];
    const PositionKey key{bitsOf(p.x), bitsOf(p.y), bitsOf(p.z)};
    auto [it, inserted] = index.try_emplace(key, static_cast<std::uint32_t>(welding.positions.size()));
    if (inserted) welding.positions.push_back(p);
    welding.vertexOf[i] = it->second;
  }
  return welding;
}

}  // namespace avatara::geometry
