#include "runtime/pipeline/control_protocol.h"

#include "runtime/core/limits.h"

#include <cmath>
#include <sstream>

#include "runtime/core/atomic_file.h"
#include "runtime/core/number.h"
#include "runtime/core/xml_file.h"
#include "runtime/core/xml_text.h"

namespace avatara::pipeline {

namespace {

using pugi::xml_node;

// The longest performance Avatara makes (docs/limits.md); a later time would have the player
// and the splicer allocate for it.
constexpr double kLatest = limits::kMaxPerformanceSeconds;

void appendTimes(xml_node node, std::initializer_list<std::pair<const char*, double>> times) {
  for (const auto& [name, value] : times) node.append_attribute(name) = xml_text::number(value).c_str();
}

// Reads the attributes of one command, remembering the first problem.
class CommandReader {
 public:
  CommandReader(const XmlFile& file, const xml_node& node) : file_(file), node_(node) {}

  double number(const char* name, double lo, double hi, std::optional<double> fallback = std::nullopt) {
    const pugi::xml_attribute a = node_.attribute(name);
    if (!a) {
      if (!fallback) fail("needs attribute '" + std::string(name) + "'");
      return fallback.value_or(0.0);
    }
    double value = 0.0;
    if (!parseNumber(std::string_view(a.value()), value, lo, hi)) {
      std::ostringstream range;
      range << lo << ".." << hi;
      fail("attribute '" + std::string(name) + "' must be a number in " + range.str() + ", got '" + a.value() + "'");
    }
    return value;
  }
  double time(const char* name) { return number(name, -kLatest, kLatest); }
  std::string text(const char* name) {
    const pugi::xml_attribute a = node_.attribute(name);
    if (!a || !*a.value()) fail("needs attribute '" + std::string(name) + "'");
    return a.value();
  }
  void ordered(double start, double end, const char* what) {
    if (end < start) fail(std::string(what) + " ends before it starts");
  }
  Status status() const { return error_ ? Status(*error_) : success(); }

 private:
  void fail(const std::string& what) {
    if (!error_) error_ = file_.error(node_, describe(node_) + " " + what);
  }
  const XmlFile& file_;
  xml_node node_;
  std::optional<Error> error_;
};

}  // namespace

void appendViseme(xml_node parent, const speech::VisemeSegment& s, double offset) {
  xml_node v = parent.append_child("viseme");
  v.append_attribute("id") = s.viseme;
  appendTimes(v, {{"start", offset + s.start}, {"end", offset + s.end}});
  v.append_attribute("phonemes") = s.phonemes.c_str();
}

void writeControlProtocol(const Schedule& s, pugi::xml_document& into) {
  into.reset();
  xml_node protocol = into.append_child("control-protocol");
  protocol.append_attribute("version") = kControlProtocolVersion;
  protocol.append_attribute("audio-offset") = xml_text::number(s.audioOffset).c_str();
  protocol.append_attribute("duration") = xml_text::number(s.duration).c_str();
  if (!s.blinks) protocol.append_attribute("blinks") = "off";
  if (!s.life) protocol.append_attribute("life") = "off";
  for (const ScheduledWord& w : s.words) {
    xml_node word = protocol.append_child("word");
    word.append_attribute("text") = w.text.c_str();
    appendTimes(word, {{"start", w.start}, {"end", w.end}});
  }
  for (const speech::VisemeSegment& v : s.visemes) appendViseme(protocol, v);
  for (const ScheduledExpression& e : s.expressions) {
    xml_node n = protocol.append_child("expression");
    n.append_attribute("name") = e.name.c_str();
    n.append_attribute("intensity") = xml_text::number(e.intensity).c_str();
    appendTimes(n, {{"approach", e.approach}, {"peak", e.peak}, {"relax", e.relax}, {"end", e.end}});
  }
  for (const ScheduledMovement& g : s.gestures) {
    xml_node n = protocol.append_child("gesture");
    n.append_attribute("function") = g.kind.c_str();
    appendTimes(n, {{"start", g.start}, {"stroke", g.stroke}, {"end", g.end}});
    n.append_attribute("intensity") = xml_text::number(g.intensity).c_str();
  }
  for (const ScheduledMovement& h : s.head) {
    xml_node n = protocol.append_child("head");
    n.append_attribute("action") = h.kind.c_str();
    appendTimes(n, {{"start", h.start}, {"end", h.end}});
    if (h.intensity != 1.0f) n.append_attribute("intensity") = xml_text::number(h.intensity).c_str();
    if (h.repetitions > 0) n.append_attribute("repetitions") = h.repetitions;
  }
  for (const ScheduledMovement& g : s.gaze) {
    xml_node n = protocol.append_child("gaze");
    n.append_attribute("target") = g.kind.c_str();
    appendTimes(n, {{"start", g.start}, {"end", g.end}});
    if (g.intensity != 1.0f) n.append_attribute("intensity") = xml_text::number(g.intensity).c_str();
  }
}

Status saveControlProtocol(const Schedule& schedule, const std::filesystem::path& file) {
  pugi::xml_document document;
  writeControlProtocol(schedule, document);
  std::ostringstream text;
  document.save(text, "  ");
  return writeFileAtomically(file, text.str());
}

Result<Schedule> readControlProtocol(const XmlFile& file) {
  const xml_node protocol = file.root();
  if (std::string_view(protocol.name()) != "control-protocol")
    return file.error(protocol, "the root element must be <control-protocol>");
  if (protocol.attribute("version").as_int() != kControlProtocolVersion)
    return file.error(protocol, "control protocol version '" + std::string(protocol.attribute("version").value()) +
                                    "' is not supported (this reader knows version " + std::to_string(kControlProtocolVersion) + ")");
  Schedule s;
  {
    CommandReader r(file, protocol);
    s.duration = r.number("duration", 0.0, kLatest, 0.0);
    s.audioOffset = r.number("audio-offset", -60.0, 60.0, 0.0);
    AVATARA_CHECK(r.status());
    for (const char* layer : {"blinks", "life"}) {
      const std::string_view value = protocol.attribute(layer).value();
      if (!value.empty() && value != "on" && value != "off")
        return file.error(protocol, std::string("attribute '") + layer + "' must be on or off, got '" + std::string(value) + "'");
      (std::string_view(layer) == "blinks" ? s.blinks : s.life) = value != "off";
    }
  }
  for (xml_node n : protocol.children()) {
    if (n.type() != pugi::node_element) continue;
    const std::string_view kind = n.name();
    CommandReader r(file, n);
    if (kind == "viseme") {
      speech::VisemeSegment v;
      v.viseme = int(r.number("id", 1, speech::kNeutralViseme));
      v.start = r.time("start"), v.end = r.time("end");
      v.phonemes = n.attribute("phonemes").value();
      r.ordered(v.start, v.end, "the viseme");
      s.visemes.push_back(std::move(v));
    } else if (kind == "expression") {
      ScheduledExpression e;
      e.name = r.text("name");
      e.intensity = float(r.number("intensity", 0.0, 2.0, 1.0));
      e.approach = r.time("approach"), e.peak = r.time("peak"), e.relax = r.time("relax"), e.end = r.time("end");
      r.ordered(e.approach, e.peak, "the approach");
      r.ordered(e.peak, e.relax, "the hold");
      r.ordered(e.relax, e.end, "the relaxation");
      s.expressions.push_back(std::move(e));
    } else if (kind == "head" || kind == "gaze") {
      ScheduledMovement m;
      m.kind = r.text(kind == "head" ? "action" : "target");
      m.start = m.stroke = r.time("start");
      m.end = r.time("end");
      m.intensity = float(r.number("intensity", 0.0, 2.0, 1.0));
      if (kind == "head") m.repetitions = int(r.number("repetitions", 0, 20, 0));
      r.ordered(m.start, m.end, "the movement");
      (kind == "head" ? s.head : s.gaze).push_back(std::move(m));
    } else if (kind == "gesture") {
      ScheduledMovement g;
      g.kind = r.text("function");
      g.start = r.time("start"), g.stroke = r.time("stroke"), g.end = r.time("end");
      g.intensity = float(r.number("intensity", 0.0, 1.0, 1.0));
      r.ordered(g.start, g.stroke, "the preparation");
      r.ordered(g.stroke, g.end, "the retraction");
      s.gestures.push_back(std::move(g));
    } else if (kind == "word") {
      ScheduledWord w;
      w.text = n.attribute("text").value();
      w.start = r.time("start"), w.end = r.time("end");
      r.ordered(w.start, w.end, "the word");
      s.words.push_back(std::move(w));
    }
    AVATARA_CHECK(r.status());
  }
  return s;
}

Result<Schedule> loadControlProtocol(const std::filesystem::path& file) {
  AVATARA_TRY(xml, XmlFile::load(file));
  return readControlProtocol(xml);
}

}  // namespace avatara::pipeline
