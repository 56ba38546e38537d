#include "runtime/face/muscle_layout.h"

#include "runtime/core/angles.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "runtime/core/xml_file.h"
#include "runtime/model/region_reader.h"

namespace avatara::face {

namespace {

using pugi::xml_node;

Result<Side> readSide(const XmlFile& xml, xml_node node) {
  const std::string side = xml.text(node, "side", "centre");
  if (side == "left") return Side::Left;
  if (side == "right") return Side::Right;
  if (side == "centre" || side == "center") return Side::Centre;
  return xml.error(node, "attribute 'side' must be left, right or centre, got '" + side + "'");
}

class LayoutReader {
 public:
  explicit LayoutReader(const XmlFile& xml) : xml_(xml) {}

  Result<MuscleLayout> read() {
    const xml_node root = xml_.root();
    if (std::string_view(root.name()) != "muscle-layout")
      return xml_.error(root, "the root element must be <muscle-layout>");
    AVATARA_CHECK(xml_.allowAttributes(root, {"version", "mesh", "symmetry-x"}));
    AVATARA_CHECK(xml_.allowChildren(root, {"region", "linear", "sphincter", "jaw", "eyelid", "lip", "tongue"}));
    AVATARA_TRY(version, xml_.number(root, "version", 1.0f));
    if (version != 1.0f) return xml_.error(root, "version " + std::to_string(int(version)) + " is not supported (expected 1)");
    layout_.file = xml_.path();
    AVATARA_TRY(mesh, xml_.text(root, "mesh"));
    layout_.mesh = mesh;
    AVATARA_TRY(symmetry, xml_.number(root, "symmetry-x", 0.0f));
    layout_.symmetryX = symmetry;

    // Regions first: muscles may name a region written after them.
    for (xml_node node : root.children("region")) AVATARA_CHECK(readRegion(node));
    for (xml_node node : root.children()) {
      const std::string_view kind = node.name();
      if (kind == "linear") AVATARA_CHECK(readLinear(node));
      else if (kind == "sphincter") AVATARA_CHECK(readSphincter(node));
      else if (rotatorKind(kind)) AVATARA_CHECK(readRotator(node));
    }
    return std::move(layout_);
  }

 private:
  Status claimName(xml_node node, const std::string& name) {
    if (!names_.insert(name).second) return xml_.error(node, "the name '" + name + "' is used twice");
    return success();
  }

  // A partner is on the other side: naming oneself would leave the other side without the
  // muscle, and the knowledge base's references to it unresolved far from the cause.
  Status checkMirror(xml_node node, const std::string& name, const std::string& mirror) {
    if (mirror != name) return success();
    return xml_.error(node, "'mirror' names the muscle itself; it names the partner on the other side (" + mirroredName(name) + ")");
  }

  Status checkRegion(xml_node node, const std::string& name) {
    if (!name.empty() && !layout_.findRegion(name)) return xml_.error(node, "no <region name=\"" + name + "\"> in the layout");
    return success();
  }

  Status readRegion(xml_node node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"name"}));
    AVATARA_TRY(name, xml_.text(node, "name"));
    if (layout_.findRegion(name)) return xml_.error(node, "a region named '" + name + "' already exists");
    // Vertex ids are checked against the mesh when the layout is bound.
    AVATARA_TRY(definition, model::readRegionDefinition(xml_, node, std::numeric_limits<std::size_t>::max()));
    layout_.regions.push_back({name, std::move(definition)});
    return success();
  }

  Status readLinear(xml_node node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"name", "side", "mirror", "attachment", "insertion", "zone-angle",
                                              "inner-radius", "outer-radius", "elasticity", "region"}));
    AVATARA_CHECK(xml_.allowChildren(node, {}));
    LinearMuscleSpec spec;
    AVATARA_TRY(name, xml_.text(node, "name"));
    AVATARA_CHECK(claimName(node, name));
    AVATARA_TRY(side, readSide(xml_, node));
    AVATARA_TRY(v1, xml_.vec3(node, "attachment"));
    AVATARA_TRY(v2, xml_.vec3(node, "insertion"));
    AVATARA_TRY(omega, xml_.number(node, "zone-angle"));
    AVATARA_TRY(rs, xml_.number(node, "inner-radius"));
    AVATARA_TRY(rf, xml_.number(node, "outer-radius"));
    AVATARA_TRY(k, xml_.number(node, "elasticity"));
    if (v1 == v2) return xml_.error(node, "'attachment' and 'insertion' must differ");
    if (omega <= 0.0f || omega >= 180.0f) return xml_.error(node, "attribute 'zone-angle' must be in (0, 180) degrees");
    if (rs <= 0.0f) return xml_.error(node, "attribute 'inner-radius' must be positive");
    if (rf <= rs) return xml_.error(node, "attribute 'outer-radius' must exceed 'inner-radius' (Rf > Rs)");
    // K is how far the insertion's skin moves at full contraction: never further than the
    // muscle reaches (Rf), or the skin would fold over itself.
    if (k < 0.0f || k > rf) return xml_.error(node, "attribute 'elasticity' must be 0 to the outer radius (" + std::to_string(rf) + ")");
    spec.muscle = {name, v1, v2, omega * kDegree, rs, rf, k};
    spec.side = side;
    spec.mirror = xml_.text(node, "mirror", "");
    AVATARA_CHECK(checkMirror(node, name, spec.mirror));
    spec.region = xml_.text(node, "region", "");
    AVATARA_CHECK(checkRegion(node, spec.region));
    layout_.linear.push_back(std::move(spec));
    return success();
  }

  Status readSphincter(xml_node node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"name", "center", "semi-axes", "elasticity", "push", "region"}));
    AVATARA_CHECK(xml_.allowChildren(node, {}));
    SphincterSpec spec;
    AVATARA_TRY(name, xml_.text(node, "name"));
    AVATARA_CHECK(claimName(node, name));
    AVATARA_TRY(center, xml_.vec3(node, "center"));
    AVATARA_TRY(axesText, xml_.text(node, "semi-axes"));
    float lx = 0.0f, ly = 0.0f;
    char tail = 0;
    if (std::sscanf(axesText.c_str(), "%f %f %c", &lx, &ly, &tail) != 2 || !(lx > 0.0f) || !(ly > 0.0f) ||
        !std::isfinite(lx) || !std::isfinite(ly))
      return xml_.error(node, "attribute 'semi-axes' must be two positive numbers, got '" + axesText + "'");
    AVATARA_TRY(k, xml_.number(node, "elasticity"));
    AVATARA_TRY(push, xml_.number(node, "push", 0.0f));
    if (k < 0.0f || k > 1.0f) return xml_.error(node, "attribute 'elasticity' must be in [0, 1] (a fraction of the way to the centre)");
    spec.muscle = {name, center, {lx, ly}, k, push};
    spec.region = xml_.text(node, "region", "");
    AVATARA_CHECK(checkRegion(node, spec.region));
    layout_.sphincters.push_back(std::move(spec));
    return success();
  }

  Status readRotator(xml_node node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"name", "side", "mirror", "pivot", "min-angle", "max-angle"}));
    AVATARA_CHECK(xml_.allowChildren(node, {"turn", "slide"}));
    RotatorSpec spec;
    AVATARA_TRY(name, xml_.text(node, "name"));
    AVATARA_CHECK(claimName(node, name));
    AVATARA_TRY(side, readSide(xml_, node));
    AVATARA_TRY(pivot, xml_.vec3(node, "pivot"));
    AVATARA_TRY(lo, xml_.number(node, "min-angle", 0.0f));
    AVATARA_TRY(hi, xml_.number(node, "max-angle"));
    if (lo > hi) return xml_.error(node, "'min-angle' must not exceed 'max-angle'");
    if (std::abs(lo) > 90.0f || std::abs(hi) > 90.0f) return xml_.error(node, "angles must be within ±90 degrees");
    spec.rotator = {name, *rotatorKind(node.name()), pivot,
                    lo * kDegree, hi * kDegree};
    spec.side = side;
    spec.mirror = xml_.text(node, "mirror", "");
    AVATARA_CHECK(checkMirror(node, name, spec.mirror));
    for (xml_node turn : node.children("turn")) {
      AVATARA_CHECK(xml_.allowAttributes(turn, {"mesh", "region"}));
      AVATARA_TRY(mesh, xml_.text(turn, "mesh"));
      RotatorTarget target{mesh, xml_.text(turn, "region", "")};
      AVATARA_CHECK(checkRegion(turn, target.region));
      spec.targets.push_back(std::move(target));
    }
    for (xml_node slide : node.children("slide")) {
      AVATARA_CHECK(xml_.allowAttributes(slide, {"mesh", "region", "offset"}));
      AVATARA_TRY(mesh, xml_.text(slide, "mesh"));
      const std::string region = xml_.text(slide, "region", "");  // none: the whole mesh
      AVATARA_TRY(offset, xml_.vec3(slide, "offset"));
      AVATARA_CHECK(checkRegion(slide, region));
      spec.slides.push_back({mesh, region, offset});
    }
    if (spec.targets.empty()) return xml_.error(node, "needs at least one <turn mesh=\"...\"> saying what it turns");
    layout_.rotators.push_back(std::move(spec));
    return success();
  }

  const XmlFile& xml_;
  MuscleLayout layout_;
  std::set<std::string> names_;
};

glm::vec3 reflect(const glm::vec3& p, float planeX) { return {2.0f * planeX - p.x, p.y, p.z}; }

model::RegionShape reflect(model::RegionShape shape, float planeX) {
  using Kind = model::RegionShape::Kind;
  switch (shape.kind) {
    case Kind::Box: {
      const float lo = 2.0f * planeX - shape.b.x, hi = 2.0f * planeX - shape.a.x;
      shape.a.x = lo;
      shape.b.x = hi;
      break;
    }
    case Kind::Sphere:
    case Kind::Ellipsoid:
      shape.a = reflect(shape.a, planeX);
      break;
    case Kind::HalfSpace:
      shape.a = reflect(shape.a, planeX);
      shape.b.x = -shape.b.x;
      break;
    case Kind::Facing:
      shape.b.x = -shape.b.x;
      break;
    case Kind::Vertices:
    case Kind::Painted:
      break;  // vertex ids have no mirror without a symmetry map of the mesh
  }
  return shape;
}

Side opposite(Side side) { return side == Side::Left ? Side::Right : side == Side::Right ? Side::Left : Side::Centre; }


// The mirrored region's name, creating it the first time.
std::string mirrorRegion(MuscleLayout& layout, const std::string& name) {
  if (name.empty()) return name;
  const std::string mirrored = mirroredName(name);
  if (mirrored == name || layout.findRegion(mirrored)) return mirrored;
  NamedRegion copy = *layout.findRegion(name);
  copy.name = mirrored;
  copy.definition = mirrorRegionDefinition(std::move(copy.definition), layout.symmetryX);
  layout.regions.push_back(std::move(copy));
  return mirrored;
}

}  // namespace

const char* toString(Side side) {
  switch (side) {
    case Side::Left: return "left";
    case Side::Right: return "right";
    case Side::Centre: return "centre";
  }
  return "centre";
}

const NamedRegion* MuscleLayout::findRegion(const std::string& name) const {
  for (const NamedRegion& r : regions)
    if (r.name == name) return &r;
  return nullptr;
}

Side MuscleLayout::sideOf(const std::string& name) const {
  for (const LinearMuscleSpec& m : linear)
    if (m.muscle.name == name) return m.side;
  for (const RotatorSpec& r : rotators)
    if (r.rotator.name == name) return r.side;
  return Side::Centre;
}

Result<MuscleLayout> loadMuscleLayout(const std::filesystem::path& file) {
  auto xml = XmlFile::load(file);
  if (!xml) return xml.error();
  return LayoutReader(*xml).read();
}

model::RegionDefinition mirrorRegionDefinition(model::RegionDefinition definition, float symmetryX) {
  for (auto* groups : {&definition.include, &definition.exclude})
    for (auto& group : *groups)
      for (auto& shape : group.shapes) shape = reflect(shape, symmetryX);
  return definition;
}

std::string mirroredName(const std::string& name) {
  for (auto [from, to] : {std::pair<std::string_view, std::string_view>{"_left", "_right"}, {"_right", "_left"}})
    if (name.size() > from.size() && name.compare(name.size() - from.size(), from.size(), from) == 0)
      return name.substr(0, name.size() - from.size()) + std::string(to);
  return name;
}

glm::vec3 mirrorPoint(const glm::vec3& p, float symmetryX) { return reflect(p, symmetryX); }

void mirrorPartners(MuscleLayout& layout) {
  auto exists = [&](const std::string& name) {
    for (const auto& m : layout.linear)
      if (m.muscle.name == name) return true;
    for (const auto& r : layout.rotators)
      if (r.rotator.name == name) return true;
    return false;
  };
  const std::size_t linearCount = layout.linear.size();
  for (std::size_t i = 0; i < linearCount; ++i) {
    const LinearMuscleSpec& left = layout.linear[i];
    if (left.side == Side::Centre || left.mirror.empty() || exists(left.mirror)) continue;
    LinearMuscleSpec right = left;
    right.muscle.name = left.mirror;
    right.mirror = left.muscle.name;
    right.side = opposite(left.side);
    right.muscle.attachment = reflect(left.muscle.attachment, layout.symmetryX);
    right.muscle.insertion = reflect(left.muscle.insertion, layout.symmetryX);
    right.region = mirrorRegion(layout, left.region);
    layout.linear.push_back(std::move(right));
  }
  const std::size_t rotatorCount = layout.rotators.size();
  for (std::size_t i = 0; i < rotatorCount; ++i) {
    const RotatorSpec& left = layout.rotators[i];
    if (left.side == Side::Centre || left.mirror.empty() || exists(left.mirror)) continue;
    RotatorSpec right = left;
    right.rotator.name = left.mirror;
    right.mirror = left.rotator.name;
    right.side = opposite(left.side);
    right.rotator.pivot = reflect(left.rotator.pivot, layout.symmetryX);
    for (RotatorTarget& target : right.targets) target.region = mirrorRegion(layout, target.region);
    for (RotatorSlide& slide : right.slides) {
      slide.region = mirrorRegion(layout, slide.region);
      slide.offset.x = -slide.offset.x;
    }
    layout.rotators.push_back(std::move(right));
  }
}

}  // namespace avatara::face
