#include "runtime/face/muscle_layout_writer.h"

#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <vector>

#include <pugixml.hpp>

#include "runtime/core/angles.h"
#include "runtime/core/atomic_file.h"
#include "runtime/core/xml_text.h"

namespace avatara::face {

namespace {

namespace xt = xml_text;
using model::RegionShape;

std::string attr(const char* name, const std::string& value) { return std::string(" ") + name + "=\"" + xt::escape(value) + "\""; }
std::string falloff(float value) { return value > 0.0f ? attr("falloff", xt::number(value)) : std::string(); }

std::string formatShape(const RegionShape& s, const std::string& indent) {
  using Kind = RegionShape::Kind;
  switch (s.kind) {
    case Kind::Box: return indent + "<box" + attr("min", xt::vec3(s.a)) + attr("max", xt::vec3(s.b)) + falloff(s.falloff) + "/>\n";
    case Kind::Sphere:
      return indent + "<sphere" + attr("center", xt::vec3(s.a)) + attr("radius", xt::number(s.radius)) + falloff(s.falloff) + "/>\n";
    case Kind::Ellipsoid:
      return indent + "<ellipsoid" + attr("center", xt::vec3(s.a)) + attr("radii", xt::vec3(s.b)) + falloff(s.falloff) + "/>\n";
    case Kind::HalfSpace:
      return indent + "<halfspace" + attr("point", xt::vec3(s.a)) + attr("normal", xt::vec3(s.b)) + falloff(s.falloff) + "/>\n";
    case Kind::Facing:
      return indent + "<facing" + attr("direction", xt::vec3(s.b)) + attr("min-cosine", xt::number(s.radius)) +
             falloff(s.falloff) + "/>\n";
    case Kind::Vertices: {
      std::string out = indent + "<vertices>";
      for (std::size_t i = 0; i < s.vertices.size(); ++i) {
        if (i) out += ' ';
        out += std::to_string(s.vertices[i]);
      }
      return out + "</vertices>\n";
    }
    case Kind::Painted: {
      // Twelve pairs a line keeps a painted region readable and its diffs small.
      std::string out = indent + "<painted" + attr("signature", s.signature) + ">";
      for (std::size_t i = 0; i < s.vertices.size(); ++i) {
        out += i % 12 == 0 ? "\n" + indent + "  " : " ";
        out += std::to_string(s.vertices[i]) + " " + xt::number(s.weights[i]);
      }
      return out + "\n" + indent + "</painted>\n";
    }
  }
  return {};
}

std::string formatRegion(const NamedRegion& region, const std::string& indent) {
  const model::RegionDefinition& d = region.definition;
  std::string out = indent + "<region" + attr("name", region.name) + ">\n";
  const std::string inner = indent + "  ";
  if (d.include.size() == 1 && d.exclude.empty()) {
    for (const RegionShape& shape : d.include.front().shapes) out += formatShape(shape, inner);
  } else {
    for (const auto& [groups, tag] : {std::pair{&d.include, "include"}, std::pair{&d.exclude, "exclude"}})
      for (const model::RegionGroup& group : *groups) {
        out += inner + "<" + tag + ">\n";
        for (const RegionShape& shape : group.shapes) out += formatShape(shape, inner + "  ");
        out += inner + "</" + tag + ">\n";
      }
  }
  return out + indent + "</region>\n";
}

std::string sided(Side side, const std::string& mirror) {
  std::string out;
  if (side != Side::Centre) out += attr("side", toString(side));
  if (!mirror.empty()) out += attr("mirror", mirror);
  return out;
}

std::string formatLinear(const LinearMuscleSpec& spec, const std::string& indent) {
  // Three lines, as the sample writes them: who it is, where it lies, how it pulls.
  const LinearMuscle& m = spec.muscle;
  const std::string wrap = "\n" + indent + std::string(std::string_view("<linear ").size(), ' ');
  return indent + "<linear" + attr("name", m.name) + sided(spec.side, spec.mirror) +  //
         wrap + attr("attachment", xt::vec3(m.attachment)).substr(1) + attr("insertion", xt::vec3(m.insertion)) +  //
         wrap + attr("zone-angle", xt::number(m.zoneAngle, kDegree)).substr(1) +
         attr("inner-radius", xt::number(m.innerRadius)) + attr("outer-radius", xt::number(m.outerRadius)) +
         attr("elasticity", xt::number(m.elasticity)) + (spec.region.empty() ? std::string() : attr("region", spec.region)) +
         "/>\n";
}

std::string formatSphincter(const SphincterSpec& spec, const std::string& indent) {
  const SphincterMuscle& m = spec.muscle;
  return indent + "<sphincter" + attr("name", m.name) + attr("center", xt::vec3(m.center)) +
         attr("semi-axes", xt::number(m.semiAxes.x) + " " + xt::number(m.semiAxes.y)) +
         attr("elasticity", xt::number(m.elasticity)) + attr("push", xt::number(m.push)) +
         (spec.region.empty() ? std::string() : attr("region", spec.region)) + "/>\n";
}

std::string formatRotator(const RotatorSpec& spec, const std::string& indent) {
  const Rotator& r = spec.rotator;
  const char* tag = rotatorTag(r.kind);
  std::string out = indent + "<" + tag + attr("name", r.name) + sided(spec.side, spec.mirror) + attr("pivot", xt::vec3(r.pivot)) +
                    attr("min-angle", xt::number(r.minAngle, kDegree)) + attr("max-angle", xt::number(r.maxAngle, kDegree)) + ">\n";
  for (const RotatorTarget& t : spec.targets)
    out += indent + "  <turn" + attr("mesh", t.mesh) + (t.region.empty() ? std::string() : attr("region", t.region)) + "/>\n";
  for (const RotatorSlide& s : spec.slides)
    out += indent + "  <slide" + attr("mesh", s.mesh) + (s.region.empty() ? std::string() : attr("region", s.region)) +
           attr("offset", xt::vec3(s.offset)) + "/>\n";
  return out + indent + "</" + tag + ">\n";
}

std::string formatRoot(const MuscleLayout& layout) {
  return "<muscle-layout version=\"1\"" + attr("mesh", layout.mesh) + attr("symmetry-x", xt::number(layout.symmetryX)) + ">";
}

// One element of a layout file, whatever its kind, by the name it is known by.
struct Item {
  std::string kind;  // the tag: region, linear, sphincter, jaw, eyelid, lip
  std::string name;
  std::string text(const MuscleLayout& layout, const std::string& indent) const;
  bool sameIn(const MuscleLayout& a, const MuscleLayout& b) const;
};

template <typename T, typename Name>
const T* find(const std::vector<T>& items, const std::string& name, Name nameOf) {
  for (const T& item : items)
    if (nameOf(item) == name) return &item;
  return nullptr;
}

const NamedRegion* region(const MuscleLayout& l, const std::string& n) { return find(l.regions, n, [](auto& r) { return r.name; }); }
const LinearMuscleSpec* linear(const MuscleLayout& l, const std::string& n) {
  return find(l.linear, n, [](auto& m) { return m.muscle.name; });
}
const SphincterSpec* sphincter(const MuscleLayout& l, const std::string& n) {
  return find(l.sphincters, n, [](auto& m) { return m.muscle.name; });
}
const RotatorSpec* rotator(const MuscleLayout& l, const std::string& n, const std::string& kind) {
  const RotatorSpec* r = find(l.rotators, n, [](auto& m) { return m.rotator.name; });
  if (!r || kind != rotatorTag(r->rotator.kind)) return nullptr;
  return r;
}

template <typename T>
bool same(const T* a, const T* b) { return a && b && *a == *b; }

std::string Item::text(const MuscleLayout& l, const std::string& indent) const {
  if (kind == "region") return formatRegion(*region(l, name), indent);
  if (kind == "linear") return formatLinear(*linear(l, name), indent);
  if (kind == "sphincter") return formatSphincter(*sphincter(l, name), indent);
  return formatRotator(*rotator(l, name, kind), indent);
}

bool Item::sameIn(const MuscleLayout& a, const MuscleLayout& b) const {
  if (kind == "region") return same(region(a, name), region(b, name));
  if (kind == "linear") return same(linear(a, name), linear(b, name));
  if (kind == "sphincter") return same(sphincter(a, name), sphincter(b, name));
  return same(rotator(a, name, kind), rotator(b, name, kind));
}

bool existsIn(const MuscleLayout& l, const Item& item) {
  if (item.kind == "region") return region(l, item.name);
  if (item.kind == "linear") return linear(l, item.name);
  if (item.kind == "sphincter") return sphincter(l, item.name);
  return rotator(l, item.name, item.kind);
}

// Jaws, eyelids and lips are written together, after the muscles.
std::string groupOf(const std::string& kind) { return rotatorKind(kind) ? "rotator" : kind; }

std::vector<Item> itemsOf(const MuscleLayout& l) {
  std::vector<Item> items;
  for (const auto& r : l.regions) items.push_back({"region", r.name});
  for (const auto& m : l.linear) items.push_back({"linear", m.muscle.name});
  for (const auto& m : l.sphincters) items.push_back({"sphincter", m.muscle.name});
  for (const auto& r : l.rotators) items.push_back({rotatorTag(r.rotator.kind), r.rotator.name});
  return items;
}

}  // namespace

std::string formatMuscleLayout(const MuscleLayout& layout) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + formatRoot(layout) + "\n";
  for (const Item& item : itemsOf(layout)) out += item.text(layout, "  ");
  return out + "</muscle-layout>\n";
}

std::string mergeMuscleLayout(std::string_view original, const MuscleLayout& before, const MuscleLayout& after) {
  pugi::xml_document doc;
  if (!doc.load_buffer(original.data(), original.size())) return formatMuscleLayout(after);
  const pugi::xml_node root = doc.document_element();
  // pugixml's offset of an element is that of its name, one past the '<'.
  auto openOf = [](const pugi::xml_node& node) { return std::size_t(node.offset_debug()) - 1; };
  const xt::Span rootSpan = xt::elementSpan(original, openOf(root));
  if (rootSpan.end == rootSpan.begin) return formatMuscleLayout(after);

  std::vector<xt::Edit> edits;
  if (before.mesh != after.mesh || before.symmetryX != after.symmetryX)
    edits.push_back({xt::startTagSpan(original, openOf(root)), formatRoot(after)});

  std::map<std::string, std::size_t> lastEndOfKind;  // where new elements of a kind go
  std::vector<Item> inFile;
  for (pugi::xml_node node : root.children()) {
    if (node.type() != pugi::node_element) continue;
    const Item item{node.name(), node.attribute("name").value()};
    inFile.push_back(item);
    const std::size_t open = openOf(node);
    lastEndOfKind[groupOf(item.kind)] = xt::wholeLines(original, xt::elementSpan(original, open)).end;
    if (!existsIn(after, item)) {
      edits.push_back(xt::removeElement(original, open));
    } else if (!item.sameIn(before, after)) {
      edits.push_back(xt::rewriteElement(original, open, [&](const std::string& indent) { return item.text(after, indent); }));
    }
  }

  // New elements after the last of their kind, or before the closing tag.
  const std::size_t closeLine = xt::wholeLines(original, {original.rfind("</", rootSpan.end), rootSpan.end}).begin;
  std::map<std::size_t, std::string> inserts;
  for (const Item& item : itemsOf(after)) {
    bool known = false;
    for (const Item& f : inFile) known = known || (f.kind == item.kind && f.name == item.name);
    if (known) continue;
    const auto last = lastEndOfKind.find(groupOf(item.kind));
    inserts[last != lastEndOfKind.end() ? last->second : closeLine] += item.text(after, "  ");
  }
  for (auto& [at, text] : inserts) edits.push_back({{at, at}, std::move(text)});

  return xt::applyEdits(original, std::move(edits));
}

Status saveMuscleLayout(const MuscleLayout& layout, const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::exists(file, ec)) {
    AVATARA_TRY(original, readFileBounded(file, limits::kMaxDescriptionBytes, "a muscle layout"));
    if (auto before = loadMuscleLayout(file)) return writeFileAtomically(file, mergeMuscleLayout(original, *before, layout));
  }
  return writeFileAtomically(file, formatMuscleLayout(layout));
}

}  // namespace avatara::face
