#include "runtime/body/finger_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "runtime/geometry/segment.h"

namespace avatara::body {

namespace {

constexpr int kRounds = 3;
constexpr std::size_t kLeastSkin = 20;  // vertices a finger needs to be fitted
// The thumb's carpometacarpal joint, as a share of the way from the wrist joint to the thumb's
// knuckle. Halfway makes the first metacarpal 5.0 cm long on the sample (an adult's is about
// 4.5–5); a third (6.4 cm, the joint nearer the wrist) still turned the web between thumb and
// index inside out at 40° of flexion, where the thumb lies against the index.
constexpr float kThumbBaseShare = 0.5f;

// The direction along which points spread most (power iteration on their covariance),
// oriented along `hint`.
glm::vec3 principalAxis(const std::vector<glm::vec3>& points, const glm::vec3& centre, const glm::vec3& hint) {
  float c[3][3] = {};
  for (const glm::vec3& p : points) {
    const glm::vec3 d = p - centre;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c[i][j] += d[i] * d[j];
  }
  glm::vec3 axis = glm::length(hint) > 0.0f ? glm::normalize(hint) : glm::vec3(1, 0, 0);
  for (int iteration = 0; iteration < 32; ++iteration) {
    glm::vec3 next(0.0f);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) next[i] += c[i][j] * axis[j];
    if (glm::length(next) <= 0.0f) break;
    axis = glm::normalize(next);
  }
  return glm::dot(axis, hint) < 0.0f ? -axis : axis;
}

}  // namespace

int findThumb(std::span<const std::vector<std::size_t>> chains, std::span<const glm::vec3> world) {
  if (chains.size() < 3) return -1;
  int thumb = -1;
  float farthest = -1.0f;
  for (std::size_t f = 0; f < chains.size(); ++f) {
    if (chains[f].size() < 3) return -1;
    float apart = 0.0f;
    for (const auto& other : chains) apart += glm::distance(world[chains[f][1]], world[other[1]]);
    if (apart > farthest) farthest = apart, thumb = int(f);
  }
  return thumb;
}

int fitFingersToMesh(Skeleton& skeleton, std::size_t hand, std::span<const glm::vec3> positions) {
  const std::size_t n = skeleton.size();
  if (hand >= n) return 0;
  std::vector<glm::vec3> world(n);
  for (std::size_t j = 0; j < n; ++j) {
    const int parent = skeleton.joints[j].parent;
    world[j] = (parent < 0 ? glm::vec3(0.0f) : world[std::size_t(parent)]) + skeleton.joints[j].offset;
  }
  std::vector<std::vector<std::size_t>> children(n);
  for (std::size_t j = 0; j < n; ++j)
    if (skeleton.joints[j].parent >= 0) children[std::size_t(skeleton.joints[j].parent)].push_back(j);

  // The fingers: each child of the hand and the unbranched chain that follows it.
  std::vector<std::vector<std::size_t>> fingers;
  for (std::size_t first : children[hand]) {
    std::vector<std::size_t> chain{first};
    while (children[chain.back()].size() == 1) chain.push_back(children[chain.back()].front());
    if (chain.size() < 2 || !children[chain.back()].empty()) continue;
    const bool turned = std::any_of(chain.begin(), chain.end(), [&](std::size_t j) { return skeleton.joints[j].restRotation != glm::quat(1, 0, 0, 0); });
    if (!turned) fingers.push_back(std::move(chain));
  }
  if (fingers.empty()) return 0;

  // Every bone of the skeleton (joint to each child), to find what skin is nearest a finger.
  struct Bone {
    std::size_t from, to;
    int finger;  // which finger it belongs to, −1 for none
  };
  std::vector<Bone> bones;
  std::vector<int> fingerOf(n, -1);
  for (std::size_t f = 0; f < fingers.size(); ++f)
    for (std::size_t j : fingers[f]) fingerOf[j] = int(f);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t c : children[j]) bones.push_back({j, c, fingerOf[j]});

  int moved = 0;
  std::vector<char> fitted(fingers.size(), 0);
  std::vector<std::vector<glm::vec3>> skin(fingers.size());
  for (int round = 0; round < kRounds; ++round) {
    for (auto& s : skin) s.clear();
    // Only skin near the hand can be a finger's: within a hand's length of the hand joint.
    float reach = 0.0f;
    for (const auto& finger : fingers) reach = std::max(reach, glm::distance(world[hand], world[finger.back()]));
    for (const glm::vec3& p : positions) {
      if (glm::distance(p, world[hand]) > 1.5f * reach) continue;
      const Bone* best = nullptr;
      float nearest = std::numeric_limits<float>::max();
      for (const Bone& b : bones) {
        const float d = geometry::distanceToSegment(p, world[b.from], world[b.to]);
        if (d < nearest) nearest = d, best = &b;
      }
      if (best && best->finger >= 0) skin[std::size_t(best->finger)].push_back(p);
    }
    moved = 0;
    std::fill(fitted.begin(), fitted.end(), 0);
    for (std::size_t f = 0; f < fingers.size(); ++f) {
      const auto& chain = fingers[f];
      const auto& points = skin[f];
      if (points.size() < kLeastSkin) continue;
      glm::vec3 centre(0.0f);
      for (const glm::vec3& p : points) centre += p;
      centre /= float(points.size());
      const glm::vec3 axis = principalAxis(points, centre, world[chain.back()] - world[chain.front()]);
      // Each joint onto the line, at its place along it; the end at the skin's tip, less half
      // the finger's thickness (the bone ends inside the fingertip's pad).
      float tip = -std::numeric_limits<float>::max();
      std::vector<float> across;
      for (const glm::vec3& p : points) {
        const float along = glm::dot(p - centre, axis);
        tip = std::max(tip, along);
        across.push_back(glm::length(p - centre - along * axis));
      }
      std::nth_element(across.begin(), across.begin() + std::ptrdiff_t(across.size() / 2), across.end());
      const float thickness = across[across.size() / 2];
      const float knuckle = glm::dot(world[chain.front()] - centre, axis), end = tip - 0.5f * thickness;
      for (std::size_t k = 0; k < chain.size(); ++k) {
        float along = glm::dot(world[chain[k]] - centre, axis);
        if (k + 1 == chain.size()) along = end;
        // A finger of three bones: the phalanges' lengths as a hand's are, a half, three
        // tenths and a fifth of the finger from its knuckle to the end of its last bone
        // (Buryanov & Kotiuk 2010; the thumb's metacarpal and phalanges, 0.45, 0.31, 0.24).
        else if (chain.size() == 4 && k > 0) along = knuckle + (k == 1 ? 0.5f : 0.8f) * (end - knuckle);
        world[chain[k]] = centre + along * axis;
      }
      fitted[f] = 1;
      ++moved;
    }
  }
  // The thumb's first joint, its carpometacarpal, where the thenar turns about. The line through
  // the thumb's skin puts it beside the index knuckle, at the web (8 cm from the wrist on the
  // sample), so flexing it swung the thenar about its far end and folded the palm's skin. The
  // joint lies inside the thenar instead: on the line from the wrist to the thumb's second joint
  // (its knuckle), kThumbBaseShare of the way.
  if (const int thumb = findThumb(fingers, world); thumb >= 0 && fitted[std::size_t(thumb)]) {
    const auto& chain = fingers[std::size_t(thumb)];
    world[chain[0]] = world[hand] + kThumbBaseShare * (world[chain[1]] - world[hand]);
  }
  // Back to offsets, parents first (the skeleton's order).
  for (std::size_t j = 0; j < n; ++j) {
    const int parent = skeleton.joints[j].parent;
    skeleton.joints[j].offset = parent < 0 ? world[j] : world[j] - world[std::size_t(parent)];
  }
  return moved;
}

}  // namespace avatara::body
