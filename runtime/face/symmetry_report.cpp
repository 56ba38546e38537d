#include "runtime/face/symmetry_report.h"

#include <cmath>
#include <cstdio>
#include <set>

#include <glm/geometric.hpp>

#include "runtime/core/angles.h"

namespace avatara::face {

namespace {

std::string millimetres(float metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", double(metres) * 1000.0);
  return text;
}

template <typename Spec, typename NameOf>
const Spec* find(const std::vector<Spec>& specs, const std::string& name, NameOf nameOf) {
  for (const Spec& s : specs)
    if (nameOf(s) == name) return &s;
  return nullptr;
}

class Report {
 public:
  Report(const MuscleLayout& layout, float tolerance) : layout_(layout), tolerance_(tolerance) {}

  void point(const std::string& a, const std::string& b, const char* what, const glm::vec3& p, const glm::vec3& q) {
    const float off = glm::distance(mirrorPoint(p, layout_.symmetryX), q);
    if (off > tolerance_) add(a, b, std::string(what) + " " + millimetres(off) + " off its mirror");
  }
  void length(const std::string& a, const std::string& b, const char* what, float x, float y) {
    if (std::abs(x - y) > tolerance_) add(a, b, std::string(what) + " differs by " + millimetres(std::abs(x - y)));
  }
  void angle(const std::string& a, const std::string& b, const char* what, float x, float y) {
    if (std::abs(x - y) > tolerance_) {
      char text[64];
      std::snprintf(text, sizeof text, " differs by %.1f°", double(degrees(std::abs(x - y))));
      add(a, b, what + std::string(text));
    }
  }
  void region(const std::string& a, const std::string& b, const std::string& ra, const std::string& rb) {
    if (mirroredName(ra) != rb) add(a, b, "is restricted to region '" + ra + "' but its partner to '" + rb + "'");
  }
  void add(const std::string& a, const std::string& b, const std::string& what) { found_.push_back({a, b, what}); }
  std::vector<SymmetryDifference> take() { return std::move(found_); }

 private:
  const MuscleLayout& layout_;
  float tolerance_;
  std::vector<SymmetryDifference> found_;
};

// Pairs are reported once, from the left member (or the first written, when neither is left).
bool reportsPair(Side side, const std::string& name, const std::string& partner) {
  return side == Side::Left || (side == Side::Centre && name < partner);
}

}  // namespace

std::vector<SymmetryDifference> symmetryReport(const MuscleLayout& layout, float tolerance) {
  Report report(layout, tolerance);
  const auto linearName = [](const LinearMuscleSpec& s) { return s.muscle.name; };
  const auto rotatorName = [](const RotatorSpec& s) { return s.rotator.name; };
  for (const LinearMuscleSpec& a : layout.linear) {
    if (a.side == Side::Centre) continue;
    const std::string partner = a.mirror.empty() ? mirroredName(a.muscle.name) : a.mirror;
    const LinearMuscleSpec* b = find(layout.linear, partner, linearName);
    if (!b) {
      if (a.mirror.empty())
        report.add(a.muscle.name, "", std::string("has no partner on the ") + (a.side == Side::Left ? "right" : "left"));
      continue;  // a derived partner is its mirror by construction
    }
    if (!reportsPair(a.side, a.muscle.name, partner)) continue;
    const LinearMuscle &m = a.muscle, &n = b->muscle;
    report.point(m.name, n.name, "attachment", m.attachment, n.attachment);
    report.point(m.name, n.name, "insertion", m.insertion, n.insertion);
    report.angle(m.name, n.name, "zone angle", m.zoneAngle, n.zoneAngle);
    report.length(m.name, n.name, "inner radius", m.innerRadius, n.innerRadius);
    report.length(m.name, n.name, "outer radius", m.outerRadius, n.outerRadius);
    report.length(m.name, n.name, "elasticity", m.elasticity, n.elasticity);
    report.region(m.name, n.name, a.region, b->region);
  }
  for (const RotatorSpec& a : layout.rotators) {
    if (a.side == Side::Centre) continue;
    const std::string partner = a.mirror.empty() ? mirroredName(a.rotator.name) : a.mirror;
    const RotatorSpec* b = find(layout.rotators, partner, rotatorName);
    if (!b || !reportsPair(a.side, a.rotator.name, partner)) continue;
    report.point(a.rotator.name, partner, "pivot", a.rotator.pivot, b->rotator.pivot);
    report.angle(a.rotator.name, partner, "smallest angle", a.rotator.minAngle, b->rotator.minAngle);
    report.angle(a.rotator.name, partner, "largest angle", a.rotator.maxAngle, b->rotator.maxAngle);
  }
  for (const NamedRegion& a : layout.regions) {
    const std::string partner = mirroredName(a.name);
    if (partner == a.name || partner < a.name) continue;  // once per pair
    const NamedRegion* b = layout.findRegion(partner);
    if (!b || a.definition.painted() || b->definition.painted()) continue;  // painted: no mirror map
    if (!(mirrorRegionDefinition(a.definition, layout.symmetryX) == b->definition))
      report.add(a.name, partner, "is not the mirror image of its partner's shapes");
  }
  return report.take();
}

}  // namespace avatara::face
