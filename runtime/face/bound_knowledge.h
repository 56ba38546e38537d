// The face's knowledge bases compiled against one rig, as the muscle layout is compiled into
// FaceRig: action units, expressions and visemes become index tables into the rig's channels
// (values already in the rig's units, radians for rotators), so blending a frame is array
// arithmetic with no name looked up. Binding is also where a knowledge base naming a muscle the
// layout lacks is refused, with its file and line.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/core/result.h"

namespace avatara::face {

struct FaceKnowledge;
class FaceRig;

class BoundKnowledge {
 public:
  struct Term {
    std::uint32_t index;  // a channel of the rig, or an action unit of this table
    float value;
  };

  static Result<BoundKnowledge> bind(const FaceKnowledge& knowledge, const FaceRig& rig);

  // Indices follow the knowledge base's own order (knowledge.expressions[i] is expression i).
  std::optional<std::size_t> actionUnit(int id) const;
  std::optional<std::size_t> expression(std::string_view name) const;
  std::optional<std::size_t> viseme(int id) const;  // 1..20

  std::size_t actionUnitCount() const { return actionUnitChannels_.size(); }

  std::span<const Term> actionUnitChannels(std::size_t au) const { return actionUnitChannels_[au].view(terms_); }
  std::span<const Term> expressionUnits(std::size_t e) const { return expressionUnits_[e].view(terms_); }
  std::span<const Term> visemeUnits(std::size_t v) const { return visemeUnits_[v].view(terms_); }
  std::span<const Term> visemeChannels(std::size_t v) const { return visemeChannels_[v].view(terms_); }

 private:
  struct Range {
    std::uint32_t first = 0, count = 0;
    std::span<const Term> view(const std::vector<Term>& terms) const { return {terms.data() + first, count}; }
  };
  std::vector<Term> terms_;  // every table's terms, one after another
  std::vector<Range> actionUnitChannels_, expressionUnits_, visemeUnits_, visemeChannels_;
  std::vector<int> actionUnitIds_, visemeIds_;
  std::vector<std::string> expressionNames_;
};

}  // namespace avatara::face
