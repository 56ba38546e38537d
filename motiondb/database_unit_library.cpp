#include "motiondb/database_unit_library.h"

#include <algorithm>
#include <cstdlib>
#include <set>

#include "runtime/body/keyframe_clip.h"

namespace avatara::motiondb {

namespace {

// Sync points a unit's annotation did not give, as shares of the unit: a gesture prepares,
// strokes in the middle, and retracts.
constexpr float kDefaultShare[] = {0.0f, 0.3f, 0.4f, 0.5f, 0.6f, 0.75f, 1.0f};

motion::SyncPoints syncPoints(const UnitRow& u) {
  const float length = float(u.last - u.first);
  float values[7];
  for (std::size_t i = 0; i < 7; ++i) {
    auto it = u.phases.find(body::kSyncPoints[i]);
    values[i] = it != u.phases.end() ? it->second - float(u.first) : kDefaultShare[i] * length;
  }
  // A given sync point may leave a default out of order; keep them monotone.
  for (std::size_t i = 1; i < 7; ++i) values[i] = std::max(values[i], values[i - 1]);
  return {values[0], values[1], values[2], values[3], values[4], values[5], values[6]};
}

}  // namespace

Result<std::unique_ptr<DatabaseUnitLibrary>> DatabaseUnitLibrary::load(const Database& db) {
  std::unique_ptr<DatabaseUnitLibrary> library(new DatabaseUnitLibrary(db));
  AVATARA_TRY(rows, db.units());
  // Units by clip, to place transitions.
  std::map<long long, std::vector<const UnitRow*>> byClip;
  for (const UnitRow& u : rows) {
    if (u.annotations.empty()) continue;
    byClip[u.clip].push_back(&u);
    std::set<std::string> seen;
    for (const AnnotationRow& a : u.annotations) {
      if (!seen.insert(a.function).second) continue;  // the latest of several annotators' intensities is not averaged
      Unit entry;
      entry.info.id = u.id;
      entry.info.function = a.function;
      entry.info.intensity = a.intensity;
      entry.info.frameCount = u.last - u.first + 1;
      entry.info.phases = syncPoints(u);
      entry.clip = u.clip;
      entry.first = u.first;
      library->units_.push_back(entry);
    }
  }
  // Transitions blend over the window the graph was built with.
  if (auto window = db.connection().prepare("SELECT value FROM settings WHERE key = 'graph_window'"))
    if (auto row = window->step(); row && *row) library->blendFrames_ = std::size_t(std::max(1, std::atoi(window->text(0).c_str())));
  const auto unitAt = [&](long long clip, double frame) -> const UnitRow* {
    auto it = byClip.find(clip);
    if (it == byClip.end()) return nullptr;
    for (const UnitRow* u : it->second)
      if (frame >= double(u->first) && frame <= double(u->last)) return u;
    return nullptr;
  };
  AVATARA_TRY(statement, db.connection().prepare(
                             "SELECT from_clip, from_frame, to_clip, to_frame, cost, align_theta, align_x, align_z FROM transitions"));
  for (;;) {
    AVATARA_TRY(row, statement.step());
    if (!row) break;
    const UnitRow* from = unitAt(statement.integer(0), double(statement.integer(1)));
    const UnitRow* to = unitAt(statement.integer(2), double(statement.integer(3)));
    if (!from || !to || from == to) continue;
    motion::UnitTransition t;
    t.from = from->id, t.to = to->id;
    t.fromFrame = float(statement.integer(1) - (long long)from->first);
    t.toFrame = float(statement.integer(3) - (long long)to->first);
    t.cost = float(statement.real(4));
    t.align = {float(statement.real(5)), float(statement.real(6)), float(statement.real(7))};
    library->transitions_[{t.from, t.to}].push_back(t);
  }
  return library;
}

std::vector<motion::UnitInfo> DatabaseUnitLibrary::unitsFor(const std::string& function) const {
  std::vector<motion::UnitInfo> out;
  for (const Unit& u : units_)
    if (u.info.function == function) out.push_back(u.info);
  return out;
}

std::vector<motion::UnitInfo> DatabaseUnitLibrary::restUnits() const { return unitsFor("rest"); }

std::vector<std::string> DatabaseUnitLibrary::functions() const {
  std::set<std::string> names;
  for (const Unit& u : units_) names.insert(u.info.function);
  return {names.begin(), names.end()};
}

Result<body::Clip> DatabaseUnitLibrary::motion(motion::UnitId id) const {
  auto it = std::find_if(units_.begin(), units_.end(), [&](const Unit& u) { return u.info.id == id; });
  if (it == units_.end()) return Error{"no annotated unit " + std::to_string(id) + " in " + db_.file().string()};
  std::shared_ptr<const body::Clip> clip;
  {
    std::lock_guard lock(mutex_);
    auto found = clips_.find(it->clip);
    if (found != clips_.end()) clip = found->second;
  }
  if (!clip) {
    AVATARA_TRY(decoded, db_.clipMotion(it->clip));
    clip = std::make_shared<const body::Clip>(std::move(decoded));
    std::lock_guard lock(mutex_);
    clips_[it->clip] = clip;
  }
  body::Clip out;
  out.name = clip->name + "#" + std::to_string(id);
  out.frameTime = clip->frameTime;
  out.jointCount = clip->jointCount;
  const auto begin = clip->poses.begin() + long(it->first * clip->jointCount);
  out.poses.assign(begin, begin + long(it->info.frameCount * clip->jointCount));
  return out;
}

std::vector<motion::UnitTransition> DatabaseUnitLibrary::transitions(motion::UnitId from, motion::UnitId to) const {
  auto it = transitions_.find({from, to});
  return it == transitions_.end() ? std::vector<motion::UnitTransition>{} : it->second;
}

}  // namespace avatara::motiondb
