// The runtime's UnitLibrary over a motion database: annotated units, rest units and the
// transitions between them are read once when it is made, clip frames decoded on first use,
// so splicing a performance touches no SQL.
#pragma once

#include <map>
#include <memory>
#include <mutex>

#include "motiondb/database.h"
#include "runtime/motion/unit_library.h"

namespace avatara::motiondb {

class DatabaseUnitLibrary final : public motion::UnitLibrary {
 public:
  static Result<std::unique_ptr<DatabaseUnitLibrary>> load(const Database& db);

  const body::Skeleton& skeleton() const override { return db_.skeleton(); }
  float framesPerSecond() const override { return db_.framesPerSecond(); }
  std::size_t blendFrames() const override { return blendFrames_; }
  std::vector<motion::UnitInfo> unitsFor(const std::string& function) const override;
  std::vector<motion::UnitInfo> restUnits() const override;
  std::vector<std::string> functions() const override;
  Result<body::Clip> motion(motion::UnitId unit) const override;
  std::vector<motion::UnitTransition> transitions(motion::UnitId from, motion::UnitId to) const override;

 private:
  explicit DatabaseUnitLibrary(const Database& db) : db_(db) {}
  struct Unit {
    motion::UnitInfo info;
    long long clip = 0;
    std::size_t first = 0;
  };
  const Database& db_;
  std::size_t blendFrames_ = 10;
  std::vector<Unit> units_;  // one entry per (unit, annotation)
  std::map<std::pair<motion::UnitId, motion::UnitId>, std::vector<motion::UnitTransition>> transitions_;
  mutable std::mutex mutex_;
  mutable std::map<long long, std::shared_ptr<const body::Clip>> clips_;
};

}  // namespace avatara::motiondb
