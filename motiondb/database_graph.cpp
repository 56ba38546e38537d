#include "motiondb/database.h"

#include <algorithm>
#include <cstring>

#include "motiondb/pose_features.h"
#include "motiondb/database_support.h"
#include "runtime/core/easing.h"
#include "runtime/motion/blend.h"

namespace avatara::motiondb {

using namespace detail;
namespace fs = std::filesystem;

Result<GraphSummary> Database::buildGraph(const GraphOptions& options, const Progress& progress) {
  AVATARA_TRY(rows, clips());
  std::vector<body::Clip> motions;
  std::vector<std::vector<float>> features;
  motions.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (progress) progress("reading clips", i, rows.size());
    AVATARA_TRY(m, clipMotion(rows[i].id));
    motions.push_back(std::move(m));
    DB_PREPARE(f, "SELECT data FROM features WHERE clip_id = ?1");
    f.bind(1, rows[i].id);
    AVATARA_TRY(row, f.step());
    std::vector<float> v;
    if (row) {
      const std::vector<std::byte> blob = f.blob(0);
      v.resize(blob.size() / sizeof(float));
      std::memcpy(v.data(), blob.data(), v.size() * sizeof(float));
    }
    if (v.size() != motions.back().frameCount() * kFeatureDimensions) v = poseFeatures(skeleton_, motions.back());
    features.push_back(std::move(v));
  }
  std::vector<GraphClip> input;
  for (std::size_t i = 0; i < rows.size(); ++i) input.push_back({&motions[i], features[i]});
  const GraphReport report = buildTransitionGraph(skeleton_, input, options, [&](std::size_t done, std::size_t total) {
    if (progress) progress("searching transitions", done, total);
  });

  auto tx = Transaction::begin(db_);
  if (!tx) return at(db_, tx.error().message);
  AVATARA_CHECK(wrap(db_, db_.execute("DELETE FROM transitions")));
  DB_PREPARE(s, "INSERT INTO transitions (from_clip, from_frame, to_clip, to_frame, blend, cost, align_theta, align_x, align_z) "
                "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)");
  for (const GraphTransition& t : report.transitions) {
    s.bind(1, rows[t.fromClip].id).bind(2, (long long)t.fromFrame).bind(3, rows[t.toClip].id).bind(4, (long long)t.toFrame);
    s.bind(5, (long long)options.window).bind(6, double(t.cost)).bind(7, double(t.align.theta));
    s.bind(8, double(t.align.x)).bind(9, double(t.align.z));
    AVATARA_CHECK(wrap(db_, s.run()));
  }
  DB_PREPARE(setting, "INSERT OR REPLACE INTO settings (key, value) VALUES (?1, ?2)");
  setting.bind(1, "graph_window").bind(2, std::to_string(options.window));
  AVATARA_CHECK(wrap(db_, setting.run()));
  setting.bind(1, "graph_threshold").bind(2, std::to_string(options.threshold));
  AVATARA_CHECK(wrap(db_, setting.run()));
  AVATARA_CHECK(wrap(db_, tx->commit()));
  GraphSummary out;
  out.frames = report.frames, out.candidates = report.candidates, out.distances = report.distances;
  out.localMinima = report.localMinima, out.pruned = report.pruned, out.transitions = report.transitions.size();
  return out;
}

Result<std::vector<TransitionRow>> Database::transitionsTouching(long long clip, std::size_t first, std::size_t last) const {
  DB_PREPARE(s, "SELECT t.id, t.from_clip, a.name, t.from_frame, t.to_clip, b.name, t.to_frame, t.blend, t.cost, "
                "t.align_theta, t.align_x, t.align_z FROM transitions t JOIN clips a ON a.id = t.from_clip JOIN clips b ON b.id = t.to_clip "
                "WHERE (t.from_clip = ?1 AND t.from_frame BETWEEN ?2 AND ?3) OR (t.to_clip = ?1 AND t.to_frame BETWEEN ?2 AND ?3) "
                "ORDER BY t.cost, t.id");
  s.bind(1, clip).bind(2, (long long)first).bind(3, (long long)last);
  std::vector<TransitionRow> out;
  for (;;) {
    AVATARA_TRY(row, s.step());
    if (!row) break;
    TransitionRow t;
    t.id = s.integer(0), t.fromClip = s.integer(1), t.fromName = s.text(2), t.fromFrame = std::size_t(s.integer(3));
    t.toClip = s.integer(4), t.toName = s.text(5), t.toFrame = std::size_t(s.integer(6)), t.blend = std::size_t(s.integer(7));
    t.cost = float(s.real(8));
    t.align = {float(s.real(9)), float(s.real(10)), float(s.real(11))};
    out.push_back(std::move(t));
  }
  return out;
}

Result<body::Clip> Database::transitionMotion(const TransitionRow& t, std::size_t before, std::size_t after) const {
  AVATARA_TRY(source, clipMotion(t.fromClip));
  AVATARA_TRY(target, t.toClip == t.fromClip ? Result<body::Clip>(source) : clipMotion(t.toClip));
  const std::size_t joints = skeleton_.size();
  const std::size_t blend = std::max<std::size_t>(1, t.blend);
  if (t.fromFrame + blend > source.frameCount() || t.toFrame + blend > target.frameCount())
    return at(db_, "transition " + std::to_string(t.id) + " runs past its clips");
  body::Clip out;
  out.name = t.fromName + " → " + t.toName;
  out.frameTime = source.frameTime;
  out.jointCount = joints;
  std::vector<body::JointPose> carried(joints), mixed(joints);
  const auto aligned = [&](std::size_t frame) {
    const auto pose = target.frame(frame);
    carried.assign(pose.begin(), pose.end());
    motion::alignPose(carried, skeleton_, t.align);
    return std::span<const body::JointPose>(carried);
  };
  for (std::size_t f = t.fromFrame - std::min(before, t.fromFrame); f < t.fromFrame; ++f) {
    const auto pose = source.frame(f);
    out.poses.insert(out.poses.end(), pose.begin(), pose.end());
  }
  for (std::size_t k = 0; k < blend; ++k) {
    const float w = blend > 1 ? smoothstep(float(k) / float(blend - 1)) : 1.0f;
    motion::blendPoses(source.frame(t.fromFrame + k), aligned(t.toFrame + k), w, mixed);
    out.poses.insert(out.poses.end(), mixed.begin(), mixed.end());
  }
  for (std::size_t f = t.toFrame + blend; f < std::min(target.frameCount(), t.toFrame + blend + after); ++f) {
    const auto pose = aligned(f);
    out.poses.insert(out.poses.end(), pose.begin(), pose.end());
  }
  return out;
}

}  // namespace avatara::motiondb
