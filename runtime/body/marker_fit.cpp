#include "runtime/body/marker_fit.h"

#include <algorithm>
#include <limits>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace avatara::body {

namespace {

using Points = std::vector<glm::vec3>;

template <typename Keep>
Points select(const Points& all, Keep keep) {
  Points out;
  for (const auto& p : all)
    if (keep(p)) out.push_back(p);
  return out;
}

glm::vec3 centroid(const Points& points) {
  glm::vec3 sum(0.0f);
  for (const auto& p : points) sum += p;
  return points.empty() ? sum : sum / float(points.size());
}

// Pulls a point toward the centre of the limb around it: the centroid of the surface within
// `radius`, repeated so that a first guess off the axis converges onto it.
glm::vec3 recentre(const Points& all, glm::vec3 guess, float radius, int rounds = 3) {
  for (int r = 0; r < rounds; ++r) {
    const Points near = select(all, [&](const glm::vec3& p) { return glm::length(p - guess) < radius; });
    if (near.size() < 6) break;
    guess = centroid(near);
  }
  return guess;
}

// The main direction of a cloud (power iteration on the covariance), pointing along `hint`.
glm::vec3 principalAxis(const Points& points, glm::vec3 hint) {
  const glm::vec3 c = centroid(points);
  glm::mat3 cov(0.0f);
  for (const auto& p : points) {
    const glm::vec3 d = p - c;
    cov += glm::mat3(d * d.x, d * d.y, d * d.z);
  }
  glm::vec3 axis = glm::normalize(hint);
  for (int i = 0; i < 32; ++i) axis = glm::normalize(cov * axis);
  return glm::dot(axis, hint) < 0.0f ? -axis : axis;
}

}  // namespace

Result<Markers> fitMarkers(const geometry::Mesh& body) {
  const Points& all = body.positions;
  if (all.size() < 100) return Error{"the mesh has too few vertices to fit a skeleton"};
  const geometry::Aabb box = body.bounds();
  const float height = box.size().y, floor = box.min.y, midX = box.center().x;
  auto at = [&](float fraction) { return floor + fraction * height; };

  // The crotch: the lowest point on the midline between a third and two thirds of the height.
  float crotch = box.max.y;
  for (const auto& p : all)
    if (std::abs(p.x - midX) < 0.006f * height && p.y > at(0.3f) && p.y < at(0.7f)) crotch = std::min(crotch, p.y);
  if (crotch >= box.max.y) return Error{"no gap between the legs: the mesh does not look like a standing figure"};

  Markers m;
  float girdle = 0.0f;
  for (const float side : {1.0f, -1.0f}) {
    const std::string s = side > 0 ? "_left" : "_right";  // the figure faces +z: its left is +x
    auto onSide = [&](const glm::vec3& p) { return side * (p.x - midX) > 0.01f * height; };
    auto legBand = [&](float lo, float hi) {
      return centroid(select(all, [&](const glm::vec3& p) { return onSide(p) && p.y > lo && p.y < hi; }));
    };
    // Legs: ankle, knee and hip from the centre of the leg at their heights.
    glm::vec3 ankle = legBand(at(0.035f), at(0.06f));
    ankle = recentre(select(all, onSide), ankle, 0.05f * height);
    const glm::vec3 belowCrotch = legBand(crotch - 0.05f * height, crotch - 0.02f * height);
    const glm::vec3 hip(belowCrotch.x - side * 0.01f * height, crotch + 0.045f * height, belowCrotch.z);
    const float kneeY = ankle.y + 0.53f * (hip.y - ankle.y);
    glm::vec3 knee = legBand(kneeY - 0.01f * height, kneeY + 0.01f * height);
    knee = recentre(select(all, onSide), knee, 0.05f * height);
    const Points foot = select(all, [&](const glm::vec3& p) { return onSide(p) && p.y < at(0.03f); });
    const glm::vec3 tip = *std::max_element(foot.begin(), foot.end(), [](auto& a, auto& b) { return a.z < b.z; });
    m["ankle" + s] = ankle;
    m["knee" + s] = knee;
    m["hip" + s] = hip;
    m["toe" + s] = glm::mix(glm::vec3(ankle.x, floor + 0.015f * height, ankle.z), tip, 0.72f);
    m["toe_tip" + s] = tip;

    // Arms: beyond the torso, above the hips. The fingertip is the farthest point out; the
    // arm's axis is the main direction of the arm's vertices.
    const Points arm = select(all, [&](const glm::vec3& p) { return side * (p.x - midX) > 0.13f * height && p.y > crotch; });
    if (arm.size() < 50) return Error{"no arms found away from the torso: the mesh should stand in an A- or T-pose"};
    const glm::vec3 fingertip = *std::max_element(arm.begin(), arm.end(), [&](auto& a, auto& b) { return side * a.x < side * b.x; });
    const Points upper = select(arm, [&](const glm::vec3& p) { return side * (p.x - midX) < side * (fingertip.x - midX) - 0.08f * height; });
    const glm::vec3 axis = principalAxis(upper, glm::vec3(side, 0.0f, 0.0f));
    const glm::vec3 through = centroid(upper);
    // The shoulder joint, the centre of the humeral head: where the arm's axis comes within
    // 0.115 of the height of the midline, and no higher than 0.022 of the height (3.7 cm on
    // an adult) under the top of the shoulder above it — the arm's axis, followed in from an
    // A-pose, runs out near the skin, and an arm turned about a point at the skin thins the
    // deltoid to nothing when it rises.
    const float toShoulder = (through.x - (midX + side * 0.115f * height)) / axis.x;
    glm::vec3 shoulder = through - axis * toShoulder;
    float top = -std::numeric_limits<float>::max();
    for (const auto& p : all)
      if (std::abs(p.x - shoulder.x) < 0.006f * height && std::abs(p.z - shoulder.z) < 0.04f * height &&
          p.y > shoulder.y - 0.05f * height && p.y < shoulder.y + 0.05f * height)
        top = std::max(top, p.y);
    if (top > shoulder.y) shoulder.y = std::min(shoulder.y, top - 0.022f * height);
    // The girdle's height, where the neck starts: the arm's axis at 0.105 of the height in.
    girdle += 0.5f * (through.y - axis.y * (through.x - (midX + side * 0.105f * height)) / axis.x);
    const float handLength = 0.108f * height;
    glm::vec3 wrist = fingertip - axis * handLength;
    wrist = recentre(arm, wrist, 0.03f * height);
    glm::vec3 elbow = glm::mix(shoulder, wrist, 0.56f);
    elbow = recentre(arm, elbow, 0.035f * height);
    m["shoulder" + s] = shoulder;
    m["elbow" + s] = elbow;
    m["wrist" + s] = wrist;
    m["fingertip" + s] = fingertip;
  }

  // The trunk: pelvis between the hips, neck base at shoulder height, chin and crown.
  auto ring = [&](float y, float halfWidth) {
    return centroid(select(all, [&](const glm::vec3& p) {
      return std::abs(p.y - y) < 0.006f * height && std::abs(p.x - midX) < halfWidth;
    }));
  };
  const glm::vec3 hips = 0.5f * (m["hip_left"] + m["hip_right"]);
  m["pelvis"] = glm::vec3(midX, hips.y + 0.01f * height, ring(hips.y, 0.12f * height).z);
  const float shoulderY = girdle;
  m["neck"] = glm::vec3(midX, shoulderY + 0.03f * height, ring(shoulderY + 0.03f * height, 0.05f * height).z);
  m["chest"] = glm::vec3(midX, glm::mix(m["pelvis"].y, m["neck"].y, 0.62f), ring(glm::mix(m["pelvis"].y, m["neck"].y, 0.62f), 0.1f * height).z);
  // The chin: the front-most point of the midline a little above the neck's base.
  glm::vec3 chin(midX, m["neck"].y + 0.035f * height, m["neck"].z);
  for (const auto& p : all)
    if (std::abs(p.x - midX) < 0.004f * height && p.y > m["neck"].y + 0.02f * height &&
        p.y < m["neck"].y + 0.045f * height && p.z > chin.z)
      chin = p;
  m["chin"] = chin;
  const glm::vec3 top = *std::max_element(all.begin(), all.end(), [](auto& a, auto& b) { return a.y < b.y; });
  // The head turns about the top of the neck, behind the jaw.
  m["head"] = glm::vec3(midX, m["neck"].y + 0.055f * height, m["neck"].z + 0.008f * height);
  m["head_top"] = glm::vec3(midX, top.y, m["head"].z);
  // The shoulder joints sit in the plane of the neck: the arm's axis, followed back to the
  // torso, lands behind them when the arms reach forward.
  for (const char* s : {"shoulder_left", "shoulder_right"}) m[s].z = m["neck"].z;
  return m;
}

}  // namespace avatara::body
