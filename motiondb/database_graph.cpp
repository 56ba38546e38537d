#include "motiondb/database.h"

#include <cstring>

#include "motiondb/pose_features.h"
#include "motiondb/database_support.h"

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

}  // namespace avatara::motiondb
