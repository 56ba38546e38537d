#include "runtime/motion/point_cloud.h"

#include <algorithm>
#include <cmath>

#include <glm/mat4x4.hpp>

#include "runtime/body/clip.h"
#include "runtime/body/skeleton.h"

namespace avatara::motion {

glm::quat FloorTransform::rotation() const { return glm::angleAxis(theta, glm::vec3(0, 1, 0)); }

glm::vec3 FloorTransform::apply(const glm::vec3& p) const {
  const float c = std::cos(theta), s = std::sin(theta);
  return {c * p.x + s * p.z + x, p.y, -s * p.x + c * p.z + z};
}

FloorTransform FloorTransform::after(const FloorTransform& first) const {
  const glm::vec3 shift = apply(glm::vec3(first.x, 0, first.z));
  return {theta + first.theta, shift.x, shift.z};
}

std::vector<std::size_t> poseJoints(const body::Skeleton& skeleton) {
  static constexpr const char* kFingers[] = {"thumb", "index", "middle", "ring", "pinky", "Thumb", "Index", "Finger"};
  std::vector<std::size_t> joints;
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const body::Joint& joint = skeleton.joints[j];
    if (std::any_of(std::begin(kFingers), std::end(kFingers), [&](const char* f) { return joint.name.find(f) != std::string::npos; }))
      continue;
    joints.push_back(j);
  }
  return joints;
}

PointClouds pointClouds(const body::Skeleton& skeleton, const body::Clip& clip, std::span<const std::size_t> joints) {
  PointClouds clouds;
  clouds.pointsPerFrame = joints.size();
  clouds.points.reserve(clip.frameCount() * joints.size());
  std::vector<glm::mat4> model(skeleton.size());
  for (std::size_t f = 0; f < clip.frameCount(); ++f) {
    body::localToModel(skeleton, clip.frame(f), model);
    for (std::size_t j : joints) clouds.points.emplace_back(model[j][3]);
  }
  return clouds;
}

Alignment alignWindows(const PointClouds& a, std::size_t i, const PointClouds& b, std::size_t j, std::size_t k) {
  // Sums over all points of the window (uniform weights). With centred coordinates q, q' the
  // best turn maximises Σ q·R(θ)q' = cosθ·A + sinθ·B, so θ = atan2(B, A) and the remaining
  // squared distance is Σ|q|² + Σ|q'|² + Σ(y − y')² − 2·√(A² + B²).
  double n = 0, sx = 0, sz = 0, tx = 0, tz = 0, sxx = 0, szz = 0, sxz = 0, szx = 0, qq = 0, tt = 0, yy = 0;
  const std::size_t count = a.pointsPerFrame * k;
  const glm::vec3* p = a.points.data() + i * a.pointsPerFrame;
  const glm::vec3* q = b.points.data() + j * b.pointsPerFrame;
  for (std::size_t m = 0; m < count; ++m) {
    const glm::vec3 u = p[m], v = q[m];
    sx += u.x, sz += u.z, tx += v.x, tz += v.z;
    sxx += u.x * v.x, szz += u.z * v.z, sxz += u.x * v.z, szx += u.z * v.x;
    qq += u.x * u.x + u.z * u.z, tt += v.x * v.x + v.z * v.z;
    yy += (u.y - v.y) * (u.y - v.y);
  }
  n = double(count);
  const double A = (sxx + szz) - (sx * tx + sz * tz) / n;
  const double B = (sxz - szx) - (sx * tz - sz * tx) / n;
  const double spreadA = qq - (sx * sx + sz * sz) / n, spreadB = tt - (tx * tx + tz * tz) / n;
  const double squared = std::max(0.0, spreadA + spreadB + yy - 2.0 * std::sqrt(A * A + B * B));
  Alignment out;
  out.transform.theta = float(std::atan2(B, A));
  // t = p̄ − R p̄'.
  const glm::vec3 turned = FloorTransform{out.transform.theta, 0, 0}.apply(glm::vec3(float(tx / n), 0, float(tz / n)));
  out.transform.x = float(sx / n) - turned.x;
  out.transform.z = float(sz / n) - turned.z;
  out.distance = float(std::sqrt(squared / n));
  return out;
}

}  // namespace avatara::motion
