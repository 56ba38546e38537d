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
  clouds.frameSums.resize(clip.frameCount());
  for (std::size_t f = 0; f < clip.frameCount(); ++f) {
    PointClouds::Sums& sums = clouds.frameSums[f];
    for (const glm::vec3& u : clouds.frame(f)) {
      sums.x += u.x, sums.z += u.z;
      const double x = u.x, y = u.y, z = u.z;
      sums.floor += x * x + z * z;
      sums.height += y * y;
    }
  }
  return clouds;
}

Alignment alignWindows(const PointClouds& a, std::size_t i, const PointClouds& b, std::size_t j, std::size_t k) {
  // Sums over all points of the window (uniform weights). With centred coordinates q, q' the
  // best turn maximises Σ q·R(θ)q' = cosθ·A + sinθ·B, so θ = atan2(B, A) and the remaining
  // squared distance is Σ|q|² + Σ|q'|² + Σ(y − y')² − 2·√(A² + B²). What each cloud gives
  // alone comes from its frames' sums; the pass over the points gathers the three cross terms,
  // in four independent partial sums each so that the additions need not wait on each other.
  // In double: Σy² + Σy'² − 2Σy·y' cancels to the small Σ(y − y')², and float products would
  // leave noise there that makes spurious local minima where the distance is nearly flat.
  const auto cross = [](const glm::vec3& u, const glm::vec3& v, double& along, double& across, double& heights) {
    const double ux = u.x, uy = u.y, uz = u.z, vx = v.x, vy = v.y, vz = v.z;
    along += ux * vx + uz * vz;
    across += ux * vz - uz * vx;
    heights += uy * vy;
  };
  const std::size_t count = a.pointsPerFrame * k;
  const glm::vec3* p = a.points.data() + i * a.pointsPerFrame;
  const glm::vec3* q = b.points.data() + j * b.pointsPerFrame;
  double along[4] = {}, across[4] = {}, heights[4] = {};  // Σ(x·x' + z·z'), Σ(x·z' − z·x'), Σy·y'
  std::size_t m = 0;
  for (; m + 4 <= count; m += 4)
    for (std::size_t l = 0; l < 4; ++l) cross(p[m + l], q[m + l], along[l], across[l], heights[l]);
  for (; m < count; ++m) cross(p[m], q[m], along[0], across[0], heights[0]);
  const double sxxzz = (along[0] + along[1]) + (along[2] + along[3]);
  const double sxzzx = (across[0] + across[1]) + (across[2] + across[3]);
  const double syy = (heights[0] + heights[1]) + (heights[2] + heights[3]);
  PointClouds::Sums sa, sb;
  for (std::size_t f = 0; f < k; ++f) {
    const PointClouds::Sums& u = a.frameSums[i + f];
    const PointClouds::Sums& v = b.frameSums[j + f];
    sa.x += u.x, sa.z += u.z, sa.floor += u.floor, sa.height += u.height;
    sb.x += v.x, sb.z += v.z, sb.floor += v.floor, sb.height += v.height;
  }
  const double sx = sa.x, sz = sa.z, tx = sb.x, tz = sb.z, qq = sa.floor, tt = sb.floor;
  const double yy = sa.height + sb.height - 2.0 * syy;
  const double n = double(count);
  const double A = sxxzz - (sx * tx + sz * tz) / n;
  const double B = sxzzx - (sx * tz - sz * tx) / n;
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
