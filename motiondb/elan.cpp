#include "motiondb/elan.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <ctime>
#include <map>
#include <sstream>

#include <pugixml.hpp>

#include "runtime/body/keyframe_clip.h"
#include "runtime/core/atomic_file.h"
#include "runtime/core/number.h"
#include "runtime/core/text.h"
#include "runtime/core/xml_file.h"

namespace avatara::motiondb {

namespace fs = std::filesystem;

namespace {

constexpr const char* kHashProperty = "avatara-content-hash";
constexpr const char* kClipProperty = "avatara-clip";

// A phase of a gesture and the sync points at its two ends.
struct Phase {
  const char* name;
  const char* from;
  const char* to;
};
constexpr Phase kPhases[] = {
    {"preparation", "start", "ready"},          {"pre-stroke-hold", "ready", "strokeStart"},
    {"stroke", "strokeStart", "strokeEnd"},     {"post-stroke-hold", "strokeEnd", "relax"},
    {"retraction", "relax", "end"},
};

long long toMilliseconds(double frame, float fps) { return std::llround(frame * 1000.0 / double(fps)); }
double toFrame(long long ms, float fps) { return double(ms) * double(fps) / 1000.0; }

// ---- writing -------------------------------------------------------------------------------

class EafWriter {
 public:
  explicit EafWriter(float fps) : fps_(fps) {
    auto declaration = doc_.append_child(pugi::node_declaration);
    declaration.append_attribute("version") = "1.0";
    declaration.append_attribute("encoding") = "UTF-8";
    root_ = doc_.append_child("ANNOTATION_DOCUMENT");
    char date[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    root_.append_attribute("AUTHOR") = "";
    root_.append_attribute("DATE") = date;
    root_.append_attribute("FORMAT") = "3.0";
    root_.append_attribute("VERSION") = "3.0";
    root_.append_attribute("xmlns:xsi") = "http://www.w3.org/2001/XMLSchema-instance";
    root_.append_attribute("xsi:noNamespaceSchemaLocation") = "http://www.mpi.nl/tools/elan/EAFv3.0.xsd";
    header_ = root_.append_child("HEADER");
    header_.append_attribute("MEDIA_FILE") = "";
    header_.append_attribute("TIME_UNITS") = "milliseconds";
    timeOrder_ = root_.append_child("TIME_ORDER");
  }

  void property(const char* name, const std::string& value) {
    auto p = header_.append_child("PROPERTY");
    p.append_attribute("NAME") = name;
    p.text() = value.c_str();
  }

  pugi::xml_node tier(const std::string& id, const char* type, const std::string& annotator = {}) {
    auto t = root_.append_child("TIER");
    t.append_attribute("LINGUISTIC_TYPE_REF") = type;
    t.append_attribute("TIER_ID") = id.c_str();
    if (!annotator.empty()) t.append_attribute("ANNOTATOR") = annotator.c_str();
    return t;
  }

  // An interval in clip frames; the end is at least 1 ms after the start.
  void annotate(pugi::xml_node tier, double first, double last, const std::string& value) {
    const long long from = toMilliseconds(first, fps_);
    const long long to = std::max(from + 1, toMilliseconds(last, fps_));
    auto a = tier.append_child("ANNOTATION").append_child("ALIGNABLE_ANNOTATION");
    a.append_attribute("ANNOTATION_ID") = ("a" + std::to_string(++annotations_)).c_str();
    // Slot ids are given in finish(), numbered in time order as ELAN numbers them.
    references_.emplace_back(a.append_attribute("TIME_SLOT_REF1"), from);
    references_.emplace_back(a.append_attribute("TIME_SLOT_REF2"), to);
    a.append_child("ANNOTATION_VALUE").text() = value.c_str();
  }

  void finish(const std::vector<FunctionRow>& taxonomy) {
    // One time slot per distinct time, in time order.
    std::map<long long, std::string> slots;
    for (const auto& [attribute, ms] : references_) slots.emplace(ms, "");
    for (auto& [ms, id] : slots) {
      id = "ts" + std::to_string(timeOrder_.select_nodes("TIME_SLOT").size() + 1);
      auto s = timeOrder_.append_child("TIME_SLOT");
      s.append_attribute("TIME_SLOT_ID") = id.c_str();
      s.append_attribute("TIME_VALUE") = ms;
    }
    for (auto& [attribute, ms] : references_) attribute.set_value(slots.at(ms).c_str());
    property("lastUsedAnnotationId", std::to_string(annotations_));
    auto type = [&](const char* id, const char* vocabulary) {
      auto t = root_.append_child("LINGUISTIC_TYPE");
      t.append_attribute("GRAPHIC_REFERENCES") = "false";
      t.append_attribute("LINGUISTIC_TYPE_ID") = id;
      t.append_attribute("TIME_ALIGNABLE") = "true";
      if (vocabulary) t.append_attribute("CONTROLLED_VOCABULARY_REF") = vocabulary;
    };
    type("unit", "unit-kinds");
    type("function", "functions");
    type("phase", "phases");
    type("sync", "sync-points");
    type("text", nullptr);
    auto language = root_.append_child("LANGUAGE");
    language.append_attribute("LANG_DEF") = "http://cdb.iso.org/lg/CDB-00130975-001";
    language.append_attribute("LANG_ID") = "eng";
    language.append_attribute("LANG_LABEL") = "English (eng)";
    int entry = 0;
    auto vocabulary = [&](const char* id, const char* description, const std::vector<std::pair<std::string, std::string>>& values) {
      auto cv = root_.append_child("CONTROLLED_VOCABULARY");
      cv.append_attribute("CV_ID") = id;
      auto d = cv.append_child("DESCRIPTION");
      d.append_attribute("LANG_REF") = "eng";
      d.text() = description;
      for (const auto& [value, meaning] : values) {
        auto e = cv.append_child("CV_ENTRY_ML");
        e.append_attribute("CVE_ID") = ("cve" + std::to_string(++entry)).c_str();
        auto v = e.append_child("CVE_VALUE");
        v.append_attribute("DESCRIPTION") = meaning.c_str();
        v.append_attribute("LANG_REF") = "eng";
        v.text() = value.c_str();
      }
    };
    std::vector<std::pair<std::string, std::string>> functions;
    for (const auto& f : taxonomy) functions.emplace_back(f.name, f.description);
    vocabulary("unit-kinds", "what a unit of the clip is",
               {{"segment", "cut, not yet annotated"}, {"gesture", "performs a function"}, {"rest", "idle"}});
    vocabulary("functions", "communicative functions (the motion database's taxonomy)", functions);
    std::vector<std::pair<std::string, std::string>> phases, syncs;
    for (const Phase& p : kPhases) phases.emplace_back(p.name, std::string(p.from) + " to " + p.to);
    for (const char* s : body::kSyncPoints) syncs.emplace_back(s, "BML sync point");
    vocabulary("phases", "gesture phases (Kendon, McNeill)", phases);
    vocabulary("sync-points", "BML 1.0 sync points", syncs);
  }

  std::string text() const {
    std::ostringstream out;
    doc_.save(out, "  ", pugi::format_default | pugi::format_no_declaration, pugi::encoding_utf8);
    return out.str();
  }

 private:
  float fps_;
  pugi::xml_document doc_;
  pugi::xml_node root_, header_, timeOrder_;
  std::vector<std::pair<pugi::xml_attribute, long long>> references_;  // a slot reference, its time
  int annotations_ = 0;
};

}  // namespace

Result<EafSummary> exportEaf(const Database& db, long long clip, const fs::path& file) {
  AVATARA_TRY(units, db.clipUnits(clip));
  AVATARA_TRY(taxonomy, db.functions());
  AVATARA_TRY(clips, db.clips());
  const auto row = std::find_if(clips.begin(), clips.end(), [&](const ClipRow& c) { return c.id == clip; });
  const float fps = db.framesPerSecond();
  EafWriter eaf(fps);
  eaf.property(kClipProperty, row->name);
  eaf.property(kHashProperty, row->contentHash);
  EafSummary summary;
  summary.clip = clip;
  summary.units = units.units.size();

  auto unitTier = eaf.tier("unit", "unit");
  for (const UnitRow& u : units.units) eaf.annotate(unitTier, double(u.first), double(u.last), u.kind);

  // The n-th annotation of every unit goes to the n-th function tier.
  std::size_t levels = 0;
  for (const UnitRow& u : units.units) levels = std::max(levels, u.annotations.size());
  for (std::size_t level = 0; level < levels; ++level) {
    const std::string suffix = level == 0 ? "" : "-" + std::to_string(level + 1);
    std::string sharedAnnotator;
    bool oneAnnotator = true, notes = false, intensities = false;
    for (const UnitRow& u : units.units) {
      if (u.annotations.size() <= level) continue;
      const AnnotationRow& a = u.annotations[level];
      if (sharedAnnotator.empty()) sharedAnnotator = a.annotator;
      oneAnnotator = oneAnnotator && a.annotator == sharedAnnotator;
      notes = notes || !a.note.empty();
      intensities = intensities || a.intensity != 1.0f;
    }
    auto functionTier = eaf.tier("function" + suffix, "function", oneAnnotator ? sharedAnnotator : std::string());
    auto annotatorTier = oneAnnotator ? pugi::xml_node() : eaf.tier("annotator" + suffix, "text");
    auto noteTier = notes ? eaf.tier("note" + suffix, "text") : pugi::xml_node();
    auto intensityTier = intensities ? eaf.tier("intensity" + suffix, "text") : pugi::xml_node();
    for (const UnitRow& u : units.units) {
      if (u.annotations.size() <= level) continue;
      const AnnotationRow& a = u.annotations[level];
      eaf.annotate(functionTier, double(u.first), double(u.last), a.function);
      if (annotatorTier) eaf.annotate(annotatorTier, double(u.first), double(u.last), a.annotator);
      if (noteTier && !a.note.empty()) eaf.annotate(noteTier, double(u.first), double(u.last), a.note);
      if (intensityTier) {
        std::ostringstream number;
        number << a.intensity;
        eaf.annotate(intensityTier, double(u.first), double(u.last), number.str());
      }
      ++summary.annotations;
    }
  }

  auto phaseTier = eaf.tier("phase", "phase");
  for (const UnitRow& u : units.units) {
    for (const Phase& p : kPhases) {
      auto from = u.phases.find(p.from), to = u.phases.find(p.to);
      if (from != u.phases.end() && to != u.phases.end() && toMilliseconds(to->second, fps) > toMilliseconds(from->second, fps))
        eaf.annotate(phaseTier, from->second, to->second, p.name);
    }
  }
  auto syncTier = eaf.tier("sync", "sync");
  for (const UnitRow& u : units.units) {
    for (const char* name : body::kSyncPoints) {
      if (auto it = u.phases.find(name); it != u.phases.end()) {
        eaf.annotate(syncTier, it->second, it->second, name);
        ++summary.syncPoints;
      }
    }
  }
  eaf.finish(taxonomy);
  AVATARA_CHECK(writeFileAtomically(file, eaf.text()));
  return summary;
}

// ---- reading -------------------------------------------------------------------------------

namespace {

struct Interval {
  long long from = 0, to = 0;  // milliseconds
  std::string value;
  int line = 0;
};

struct Tier {
  std::string id, annotator;
  int line = 0;
  std::vector<Interval> intervals;
};

// What a tier is for, from its name: "Function", "function-2", "function@ann" are all the
// function tier (level 0, 1, 0).
struct TierRole {
  std::string role;
  std::size_t level = 0;
};

TierRole roleOf(const std::string& tierId) {
  std::string name = toLower(tierId);
  if (auto at = name.find('@'); at != std::string::npos) name.resize(at);
  std::size_t level = 0;
  if (auto dash = name.rfind('-'); dash != std::string::npos && dash + 1 < name.size() &&
                                   std::all_of(name.begin() + long(dash) + 1, name.end(), ::isdigit)) {
    level = std::size_t(std::max(1, std::stoi(name.substr(dash + 1)))) - 1;
    name.resize(dash);
  }
  name = std::string(trimmed(name));
  if (name == "units" || name == "segment" || name == "segments") name = "unit";
  if (name == "functions" || name == "communicative function") name = "function";
  if (name == "phases" || name == "gesture phase" || name == "gesture phases") name = "phase";
  if (name == "sync points" || name == "sync-points" || name == "syncs") name = "sync";
  if (name == "comment" || name == "comments" || name == "notes") name = "note";
  return {name, level};
}

// A phase as gesture coders write it, or null.
const Phase* phaseNamed(const std::string& value, bool afterStroke) {
  std::string v = toLower(value);
  std::replace(v.begin(), v.end(), ' ', '-');
  std::replace(v.begin(), v.end(), '_', '-');
  if (v == "prep" || v == "preparation") return &kPhases[0];
  if (v == "pre-stroke-hold" || v == "prestroke-hold" || v == "pre-hold") return &kPhases[1];
  if (v == "stroke") return &kPhases[2];
  if (v == "post-stroke-hold" || v == "poststroke-hold" || v == "post-hold") return &kPhases[3];
  if (v == "hold") return afterStroke ? &kPhases[3] : &kPhases[1];
  if (v == "retraction" || v == "retract" || v == "recovery") return &kPhases[4];
  return nullptr;
}

class EafReader {
 public:
  explicit EafReader(const XmlFile& xml) : xml_(xml) {}

  Status read() {
    const pugi::xml_node root = xml_.root();
    if (std::string(root.name()) != "ANNOTATION_DOCUMENT")
      return xml_.error(root, "is not an ELAN file (expected <ANNOTATION_DOCUMENT>, found " + describe(root) + ")");
    const pugi::xml_node header = root.child("HEADER");
    if (const char* units = header.attribute("TIME_UNITS").as_string("milliseconds"); std::string(units) != "milliseconds")
      return xml_.error(header, std::string("TIME_UNITS is '") + units + "'; only milliseconds are understood");
    for (const auto& p : header.children("PROPERTY")) properties_[p.attribute("NAME").as_string()] = p.text().as_string();
    AVATARA_CHECK(readTimeSlots(root.child("TIME_ORDER")));
    // Alignable annotations first, then references to them (in any tier order).
    std::map<std::string, std::pair<Tier*, pugi::xml_node>> pending;
    for (const auto& t : root.children("TIER")) {
      Tier& tier = tiers_.emplace_back();
      tier.id = t.attribute("TIER_ID").as_string();
      tier.annotator = t.attribute("ANNOTATOR").as_string();
      tier.line = xml_.lineOf(t);
    }
    std::size_t index = 0;
    for (const auto& t : root.children("TIER")) {
      Tier& tier = tiers_[index++];
      for (const auto& a : t.children("ANNOTATION")) {
        if (auto aligned = a.child("ALIGNABLE_ANNOTATION")) {
          AVATARA_TRY(interval, alignedInterval(aligned));
          times_[aligned.attribute("ANNOTATION_ID").as_string()] = {interval.from, interval.to};
          tier.intervals.push_back(std::move(interval));
        } else if (auto ref = a.child("REF_ANNOTATION")) {
          pending[ref.attribute("ANNOTATION_ID").as_string()] = {&tier, ref};
        }
      }
    }
    // References may chain (a note on a note); resolve until nothing moves.
    for (bool progress = true; progress && !pending.empty();) {
      progress = false;
      for (auto it = pending.begin(); it != pending.end();) {
        const auto& [tier, ref] = it->second;
        auto target = times_.find(ref.attribute("ANNOTATION_REF").as_string());
        if (target == times_.end()) {
          ++it;
          continue;
        }
        times_[it->first] = target->second;
        tier->intervals.push_back({target->second.first, target->second.second, ref.child("ANNOTATION_VALUE").text().as_string(),
                                   xml_.lineOf(ref)});
        it = pending.erase(it);
        progress = true;
      }
    }
    if (!pending.empty()) {
      const auto& ref = pending.begin()->second.second;
      return xml_.error(ref, std::string("refers to annotation '") + ref.attribute("ANNOTATION_REF").as_string() +
                                 "', which the file does not hold");
    }
    for (Tier& tier : tiers_)
      std::sort(tier.intervals.begin(), tier.intervals.end(), [](const Interval& a, const Interval& b) { return a.from < b.from; });
    return success();
  }

  const std::vector<Tier>& tiers() const { return tiers_; }
  std::string property(const std::string& name) const {
    auto it = properties_.find(name);
    return it == properties_.end() ? std::string() : it->second;
  }
  Error error(int line, const std::string& what) const {
    return errorAt(xml_.path().string() + ":" + std::to_string(line), what);
  }

 private:
  // ELAN leaves slots inside a chain of annotations without a value; they lie, in document
  // order, between the aligned slots around them, and are spread evenly there.
  Status readTimeSlots(const pugi::xml_node& order) {
    struct Slot {
      std::string id;
      std::optional<long long> ms;
    };
    std::vector<Slot> slots;
    for (const auto& s : order.children("TIME_SLOT")) {
      Slot slot{s.attribute("TIME_SLOT_ID").as_string(), std::nullopt};
      if (slot.id.empty()) return xml_.error(s, "a TIME_SLOT without a TIME_SLOT_ID");
      if (auto value = s.attribute("TIME_VALUE")) {
        const std::string text = value.as_string();
        long long ms = 0;
        if (!parseNumber(text, ms, 0.0, 1e15)) return xml_.error(s, "TIME_VALUE '" + text + "' is not a whole number of milliseconds");
        slot.ms = ms;
      }
      slots.push_back(std::move(slot));
    }
    for (std::size_t i = 0; i < slots.size(); ++i) {
      if (slots[i].ms) {
        slots_[slots[i].id] = *slots[i].ms;
        continue;
      }
      std::size_t before = i, after = i;
      while (before > 0 && !slots[before - 1].ms) --before;
      while (after < slots.size() && !slots[after].ms) ++after;
      const bool hasBefore = before > 0, hasAfter = after < slots.size();
      if (!hasBefore && !hasAfter) return xml_.error(order, "no TIME_SLOT has a TIME_VALUE");
      const long long a = hasBefore ? *slots[before - 1].ms : *slots[after].ms;
      const long long b = hasAfter ? *slots[after].ms : a;
      const double share = double(i - before + 1) / double(after - before + 1);
      slots_[slots[i].id] = a + std::llround(double(b - a) * share);
    }
    return success();
  }

  Result<Interval> alignedInterval(const pugi::xml_node& a) {
    auto time = [&](const char* attribute) -> Result<long long> {
      const std::string id = a.attribute(attribute).as_string();
      auto it = slots_.find(id);
      if (it == slots_.end()) return xml_.error(a, std::string(attribute) + " names time slot '" + id + "', which TIME_ORDER does not hold");
      return it->second;
    };
    AVATARA_TRY(from, time("TIME_SLOT_REF1"));
    AVATARA_TRY(to, time("TIME_SLOT_REF2"));
    if (to < from) return xml_.error(a, "ends before it starts");
    return Interval{from, to, a.child("ANNOTATION_VALUE").text().as_string(), xml_.lineOf(a)};
  }

  const XmlFile& xml_;
  std::map<std::string, std::string> properties_;
  std::map<std::string, long long> slots_;
  std::map<std::string, std::pair<long long, long long>> times_;  // annotation id → its interval
  std::vector<Tier> tiers_;
};

}  // namespace

Result<ClipUnits> readEaf(const Database& db, const fs::path& file, std::optional<long long> clip, EafSummary* summary) {
  AVATARA_TRY(xml, XmlFile::load(file));
  EafReader eaf(xml);
  AVATARA_CHECK(eaf.read());
  AVATARA_TRY(clips, db.clips());
  if (!clip) {
    const std::string hash = eaf.property(kHashProperty);
    for (const ClipRow& c : clips)
      if (!hash.empty() && c.contentHash == hash) clip = c.id;
    if (!clip)
      return errorAt(file.string(), hash.empty() ? "names no clip of the database (no avatara-content-hash property); say which with --clip"
                                                 : "names a clip the database does not hold (content hash " + hash + "); say which with --clip");
  }
  const auto row = std::find_if(clips.begin(), clips.end(), [&](const ClipRow& c) { return c.id == *clip; });
  if (row == clips.end()) return errorAt(db.file().string(), "no clip " + std::to_string(*clip));
  AVATARA_TRY(taxonomy, db.functions());
  const float fps = db.framesPerSecond();
  const long long lastFrame = (long long)row->frames - 1;
  const auto frameOf = [&](long long ms) { return std::clamp<long long>(std::llround(toFrame(ms, fps)), 0, lastFrame); };

  EafSummary local;
  EafSummary& out = summary ? *summary : local;
  out.clip = *clip;
  std::map<std::string, std::vector<const Tier*>> byRole;  // role → tiers by level
  for (const Tier& tier : eaf.tiers()) {
    const TierRole r = roleOf(tier.id);
    static const char* const kRoles[] = {"unit", "function", "phase", "sync", "note", "annotator", "intensity"};
    if (std::find(std::begin(kRoles), std::end(kRoles), r.role) == std::end(kRoles)) {
      out.warnings.push_back("tier '" + tier.id + "' (line " + std::to_string(tier.line) + ") is not one Avatara reads; skipped");
      continue;
    }
    auto& levels = byRole[r.role];
    if (levels.size() <= r.level) levels.resize(r.level + 1, nullptr);
    if (levels[r.level]) return eaf.error(tier.line, "a second '" + r.role + "' tier at the same level ('" + tier.id + "')");
    levels[r.level] = &tier;
  }
  const Tier* unitTier = byRole.count("unit") ? byRole["unit"].front() : nullptr;
  const Tier* functionTier = byRole.count("function") ? byRole["function"].front() : nullptr;
  if (!unitTier && !functionTier) return errorAt(file.string(), "has neither a 'unit' nor a 'function' tier: nothing says where the units are");

  ClipUnits next;
  next.clip = *clip;
  for (const Interval& i : (unitTier ? unitTier : functionTier)->intervals) {
    UnitRow u;
    u.clip = *clip;
    u.clipName = row->name;
    u.first = std::size_t(frameOf(i.from));
    u.last = std::size_t(frameOf(i.to));
    const std::string kind = unitTier ? std::string(trimmed(i.value)) : "segment";
    u.kind = kind == "gesture" || kind == "rest" ? kind : "segment";
    if (u.last <= u.first) return eaf.error(i.line, "the unit is shorter than one frame");
    if (!next.units.empty() && u.first < next.units.back().last)
      return eaf.error(i.line, "the unit overlaps the one before it");
    next.units.push_back(std::move(u));
  }
  out.units = next.units.size();

  // Each function annotation goes to the unit it overlaps most.
  const auto unitFor = [&](const Interval& i) -> UnitRow* {
    UnitRow* best = nullptr;
    long long bestOverlap = 0;
    for (UnitRow& u : next.units) {
      const long long overlap = std::min(frameOf(i.to), (long long)u.last) - std::max(frameOf(i.from), (long long)u.first);
      if (overlap > bestOverlap) best = &u, bestOverlap = overlap;
    }
    return best;
  };
  const auto valueAt = [](const std::vector<const Tier*>& tiers, std::size_t level, const Interval& i) -> std::optional<std::string> {
    if (level >= tiers.size() || !tiers[level]) return std::nullopt;
    for (const Interval& j : tiers[level]->intervals)
      if (j.from < i.to && i.from < j.to) return std::string(trimmed(j.value));
    return std::nullopt;
  };
  for (std::size_t level = 0; level < byRole["function"].size(); ++level) {
    const Tier* tier = byRole["function"][level];
    if (!tier) continue;
    for (const Interval& i : tier->intervals) {
      AnnotationRow a;
      a.function = std::string(trimmed(i.value));
      if (std::none_of(taxonomy.begin(), taxonomy.end(), [&](const FunctionRow& f) { return f.name == a.function; })) {
        std::string names;
        for (const auto& f : taxonomy) names += (names.empty() ? "" : ", ") + f.name;
        return eaf.error(i.line, "function '" + a.function + "' is not in the database's taxonomy (" + names + ")");
      }
      UnitRow* u = unitFor(i);
      if (!u) return eaf.error(i.line, "the '" + a.function + "' annotation lies on no unit");
      a.annotator = valueAt(byRole["annotator"], level, i).value_or(tier->annotator.empty() ? "elan" : tier->annotator);
      a.note = valueAt(byRole["note"], level, i).value_or("");
      if (auto intensity = valueAt(byRole["intensity"], level, i)) {
        if (!parseNumber(*intensity, a.intensity, 0.0, 1.0))
          return eaf.error(i.line, "intensity '" + *intensity + "' is not a number within 0..1");
      }
      if (u->kind == "segment") u->kind = a.function == "rest" ? "rest" : "gesture";
      u->annotations.push_back(std::move(a));
      ++out.annotations;
    }
  }

  // Sync points: the ends of the phases, then the sync tier's points over them.
  // Times are whole milliseconds: a point written at a unit's last frame may read back up to
  // half a millisecond past it, and still belongs to that unit.
  const double slack = 0.0005 * fps;
  const auto unitAtFrame = [&](double frame, bool closing) -> UnitRow* {
    UnitRow* found = nullptr;
    for (UnitRow& u : next.units) {
      if (frame < double(u.first) - slack || frame > double(u.last) + slack) continue;
      if (!found || !closing) found = &u;  // at a shared boundary: an end belongs to the earlier unit
      if (closing) break;
    }
    return found;
  };
  std::map<UnitRow*, std::map<std::string, float>> points;
  if (byRole.count("phase") && byRole["phase"].front()) {
    bool afterStroke = false;
    UnitRow* strokeUnit = nullptr;
    for (const Interval& i : byRole["phase"].front()->intervals) {
      const Phase* p = phaseNamed(std::string(trimmed(i.value)), afterStroke);
      if (!p) return eaf.error(i.line, "phase '" + i.value + "' is not one of preparation, pre-stroke-hold, stroke, post-stroke-hold, retraction");
      UnitRow* u = unitAtFrame(toFrame((i.from + i.to) / 2, fps), false);
      if (!u) return eaf.error(i.line, "the " + std::string(p->name) + " phase lies on no unit");
      if (u != strokeUnit) afterStroke = false;
      if (p == &kPhases[2]) afterStroke = true, strokeUnit = u;
      auto& mine = points[u];
      mine[p->from] = float(toFrame(i.from, fps));
      mine[p->to] = float(toFrame(i.to, fps));
      if (p == &kPhases[2] && !mine.count("stroke")) mine["stroke"] = float(toFrame(i.from, fps));
    }
  }
  if (byRole.count("sync") && byRole["sync"].front()) {
    for (const Interval& i : byRole["sync"].front()->intervals) {
      const std::string name(trimmed(i.value));
      if (std::none_of(std::begin(body::kSyncPoints), std::end(body::kSyncPoints), [&](const char* s) { return name == s; }))
        return eaf.error(i.line, "'" + name + "' is not a BML sync point (start, ready, strokeStart, stroke, strokeEnd, relax, end)");
      const double frame = toFrame(i.from, fps);
      UnitRow* u = unitAtFrame(frame, name == "end" || name == "relax");
      if (!u) return eaf.error(i.line, "sync point " + name + " lies on no unit");
      points[u][name] = float(frame);
    }
  }
  // A file that carries phases or sync points is the annotator's word on every unit's: a unit
  // it gives none has none (the database's own estimates do not survive under it).
  const bool givesTiming = (byRole.count("phase") && byRole["phase"].front()) || (byRole.count("sync") && byRole["sync"].front());
  if (givesTiming)
    for (UnitRow& u : next.units) u.phases.clear(), u.estimated.clear();
  for (auto& [u, mine] : points) {
    for (auto& [name, frame] : mine) {
      frame = std::clamp(frame, float(u->first), float(u->last));
      ++out.syncPoints;
    }
    u->phases = std::move(mine);
  }
  return next;
}

Result<EafSummary> importEaf(Database& db, const fs::path& file, std::optional<long long> clip) {
  EafSummary summary;
  AVATARA_TRY(next, readEaf(db, file, clip, &summary));
  AVATARA_TRY(current, db.clipUnits(next.clip));
  if (auto done = db.replaceClipUnits(current, next); !done) return errorAt(file.string(), done.error().message);
  return summary;
}

}  // namespace avatara::motiondb
