#include "runtime/face/bound_knowledge.h"

#include <algorithm>

#include "runtime/core/angles.h"
#include "runtime/face/face_knowledge.h"
#include "runtime/face/face_rig.h"

namespace avatara::face {

Result<BoundKnowledge> BoundKnowledge::bind(const FaceKnowledge& kb, const FaceRig& rig) {
  BoundKnowledge b;
  for (const ActionUnit& au : kb.actionUnits) b.actionUnitIds_.push_back(au.id);

  auto begin = [&] { return Range{std::uint32_t(b.terms_.size()), 0}; };
  auto end = [&](Range r) {
    r.count = std::uint32_t(b.terms_.size()) - r.first;
    return r;
  };
  // Authored values are degrees for rotators; the rig works in radians.
  auto addChannels = [&](const std::filesystem::path& file, const std::vector<ChannelValue>& channels) -> Status {
    for (const ChannelValue& c : channels) {
      const auto index = rig.channel(c.channel);
      if (!index) return errorAt(file.string(), c.line, "unknown muscle or rotator '" + c.channel + "' (not in the muscle layout)");
      b.terms_.push_back({std::uint32_t(*index), rig.rotator(*index) ? c.value * kDegree : c.value});
    }
    return success();
  };
  auto addUnits = [&](const std::filesystem::path& file, int line, const ActionUnitWeights& units) -> Status {
    for (const auto& [id, weight] : units) {
      const auto index = b.actionUnit(id);
      if (!index) return errorAt(file.string(), line, "AU" + std::to_string(id) + " is not defined in " + kb.actionUnitFile.string());
      b.terms_.push_back({std::uint32_t(*index), weight});
    }
    return success();
  };

  for (const ActionUnit& au : kb.actionUnits) {
    Range r = begin();
    AVATARA_CHECK(addChannels(kb.actionUnitFile, au.channels));
    b.actionUnitChannels_.push_back(end(r));
  }
  for (const Expression& e : kb.expressions) {
    Range r = begin();
    AVATARA_CHECK(addUnits(kb.expressionFile, e.line, e.actionUnits));
    b.expressionUnits_.push_back(end(r));
    b.expressionNames_.push_back(e.name);
  }
  for (const Viseme& v : kb.visemes) {
    Range units = begin();
    AVATARA_CHECK(addUnits(kb.visemeFile, v.line, v.actionUnits));
    b.visemeUnits_.push_back(end(units));
    Range channels = begin();
    AVATARA_CHECK(addChannels(kb.visemeFile, v.channels));
    b.visemeChannels_.push_back(end(channels));
    b.visemeIds_.push_back(v.id);
  }
  return b;
}

std::optional<std::size_t> BoundKnowledge::actionUnit(int id) const {
  auto it = std::find(actionUnitIds_.begin(), actionUnitIds_.end(), id);
  if (it == actionUnitIds_.end()) return std::nullopt;
  return std::size_t(it - actionUnitIds_.begin());
}

std::optional<std::size_t> BoundKnowledge::expression(std::string_view name) const {
  auto it = std::find(expressionNames_.begin(), expressionNames_.end(), name);
  if (it == expressionNames_.end()) return std::nullopt;
  return std::size_t(it - expressionNames_.begin());
}

std::optional<std::size_t> BoundKnowledge::viseme(int id) const {
  auto it = std::find(visemeIds_.begin(), visemeIds_.end(), id);
  if (it == visemeIds_.end()) return std::nullopt;
  return std::size_t(it - visemeIds_.begin());
}

}  // namespace avatara::face
