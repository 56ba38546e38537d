#include "runtime/pipeline/bml_reader.h"

#include <algorithm>
#include <map>
#include <ranges>
#include <set>

#include "runtime/core/limits.h"
#include "runtime/core/number.h"
#include "runtime/core/text.h"
#include "runtime/core/xml_file.h"
#include "runtime/pipeline/bml_lexemes.h"
#include "runtime/pipeline/bml_timing.h"

namespace avatara::pipeline::bml {

using pugi::xml_node;

std::string_view localName(std::string_view name) {
  const std::size_t colon = name.rfind(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

namespace {

// "strokeStart", "stroke_start", "STROKE-START" → strokeStart; "attackPeak" (the face's) → ready.
std::optional<std::string> syncPointName(std::string_view attribute) {
  std::string folded;
  for (char c : attribute)
    if (c != '_' && c != '-') folded += char(std::tolower(static_cast<unsigned char>(c)));
  if (folded == "attackpeak") return "ready";
  for (std::string_view p : kSyncPoints)
    if (toLower(std::string(p)) == folded) return std::string(p);
  return std::nullopt;
}

// What a sync attribute's value says: a time, or another behaviour's point, plus an offset.
struct Anchor {
  std::optional<double> time;
  std::string behaviour, point;
  double offset = 0;
};

// Elements that are behaviours of BML 1.0 (or its common extensions) the avatar has no way to
// make; they are warned about as such rather than as unknown.
const std::set<std::string, std::less<>> kUnrealisedBehaviours = {
    "postureShift", "posture", "locomotion", "headDirectionShift", "lips", "curves", "event", "noise",
    "blinkemitter", "breathingemitter", "blink", "breathe", "wait", "audiofile", "controller", "animation", "sbm:event"};

class Reader {
 public:
  Reader(const XmlFile& xml, xml_node performance, SpeechWriter& writer, const KnownNames& names)
      : xml_(xml), performance_(performance), writer_(writer), names_(names) {}

  Status block(const xml_node& bml) {
    blockId_ = bml.attribute("id").value();
    if (blockId_.empty()) blockId_ = "bml@" + std::to_string(xml_.lineOf(bml));
    declared_.clear();
    skipped_.clear();
    xml_node out = performance_.append_child("block");
    out.append_attribute("id") = blockId_.c_str();
    out.append_attribute("where") = where(bml).c_str();
    std::string composition = "merge";
    std::string after;
    for (pugi::xml_attribute a : bml.attributes()) {
      const std::string_view name = localName(a.name());
      const std::string value = a.value();
      if (name == "composition") {
        composition = toLower(value);
        if (composition == "blend") composition = "merge";  // pre-1.0's name for it (Greta writes it)
        if (composition != "merge" && composition != "append" && composition != "replace") {
          writer_.warn(bml, "composition '" + value + "' is not merge, append or replace; merged");
          composition = "merge";
        }
      } else if (name == "appendAfter" || name == "chunkAfter") {
        after += (after.empty() ? "" : " ") + value;
        if (name == "chunkAfter") writer_.warn(bml, "chunkAfter is realised as appendAfter (the block starts when those end)");
      } else if (name != "id" && name != "characterId" && name != "character" && name != "lang" &&
                 std::string_view(a.name()).substr(0, 5) != "xmlns") {
        writer_.warn(bml, "attribute '" + std::string(a.name()) + "' of the block is not realised");
      }
    }
    for (char& c : after)
      if (c == ',') c = ' ';
    out.append_attribute("composition") = composition.c_str();
    if (!after.empty()) out.append_attribute("after") = after.c_str();
    // Declarations first (references may point forward), then their timing.
    std::vector<std::pair<xml_node, xml_node>> timed;  // (element, what it became)
    AVATARA_CHECK(declare(bml, timed));
    for (auto& [element, node] : timed) AVATARA_CHECK(timeAttributes(element, node));
    for (xml_node c : bml.children())
      if (c.type() == pugi::node_element && localName(c.name()) == "constraint") AVATARA_CHECK(constraintBlock(c));
    return success();
  }

 private:
  struct Declared {
    xml_node out;
    bool speech = false;
    std::set<std::string> points;  // a speech's sync ids, start, end
  };

  std::string where(const xml_node& node) const {
    return xml_.path().string() + ":" + std::to_string(xml_.lineOf(node)) + ":" + std::to_string(xml_.columnOf(node));
  }
  static std::string label(const xml_node& node) {
    const std::string id = node.attribute("id").value();
    return "<" + std::string(localName(node.name())) + (id.empty() ? "" : " id=\"" + id + "\"") + ">";
  }
  void notRealised(const xml_node& node, const std::string& what) { writer_.warn(node, label(node) + ": " + what); }

  // Warns of every attribute of `node` outside `realised` (timing attributes always realised).
  void checkAttributes(const xml_node& node, std::initializer_list<std::string_view> realised) {
    for (pugi::xml_attribute a : node.attributes()) {
      const std::string_view full = a.name(), name = localName(full);
      if (full.substr(0, 5) == "xmlns" || name == "id" || syncPointName(name) ||
          std::find(realised.begin(), realised.end(), name) != realised.end())
        continue;
      notRealised(node, "attribute '" + std::string(full) + "=\"" + a.value() + "\"' is not realised");
    }
  }

  void registerId(const xml_node& element, xml_node out, bool speech) {
    const std::string id = element.attribute("id").value();
    out.append_attribute("block") = blockId_.c_str();
    out.append_attribute("where") = where(element).c_str();
    out.append_attribute("bml-id") = (id.empty() ? std::string(localName(element.name())) + "@" + std::to_string(xml_.lineOf(element)) : id).c_str();
    if (id.empty()) return;
    if (declared_.count(id)) {
      notRealised(element, "the id is used twice in the block; references go to the first");
      return;
    }
    Declared d{out, speech, {}};
    if (speech) d.points = {"start", "end"};
    declared_[id] = std::move(d);
  }

  xml_node behaviour(const xml_node& element, const char* type) {
    xml_node b = performance_.append_child("behaviour");
    b.append_attribute("type") = type;
    registerId(element, b, false);
    return b;
  }

  void descriptions(const xml_node& element, const xml_node& out) {
    for (xml_node d : element.children())
      if (d.type() == pugi::node_element && localName(d.name()) == "description" && !(out.attribute("recording") && recordingIn(d)))
        notRealised(element, "its <description> of type '" + std::string(d.attribute("type").value()) + "' is not realised; the core behaviour is" +
                                 (recordingIn(d) && !names_.playsRecordings ? " (this program plays no recordings)" : ""));
  }

  // A prerecorded description's sound file: an element inside it whose ref, src or file names
  // an audio file that exists (beside the BML file when relative).
  std::optional<std::filesystem::path> recordingIn(const xml_node& description) const {
    static const std::set<std::string> kinds = {".wav", ".flac", ".mp3", ".ogg", ".opus", ".m4a", ".aac"};
    for (pugi::xml_node n : description.select_nodes(".//*[@ref or @src or @file]") | std::views::transform([](const pugi::xpath_node& x) { return x.node(); })) {
      for (const char* a : {"ref", "src", "file"}) {
        std::filesystem::path file = n.attribute(a).value();
        if (file.empty() || !kinds.count(toLower(file.extension().string()))) continue;
        if (file.is_relative()) file = names_.folder / file;
        std::error_code ec;
        if (std::filesystem::is_regular_file(file, ec)) return file;
      }
    }
    return std::nullopt;
  }

  Status declare(const xml_node& parent, std::vector<std::pair<xml_node, xml_node>>& timed) {
    for (xml_node e : parent.children()) {
      if (e.type() != pugi::node_element) continue;
      const std::string name(localName(e.name()));
      xml_node out;
      if (name == "speech") {
        AVATARA_TRY(u, speech(e));
        out = u;
      } else if (name == "faceLexeme" || name == "face" || name == "faceFacs" || name == "faceShift") {
        AVATARA_TRY(b, face(e, name));
        out = b;
      } else if (name == "head") {
        AVATARA_TRY(b, head(e));
        out = b;
      } else if (name == "gaze" || name == "gazeShift") {
        AVATARA_TRY(b, gaze(e, name == "gazeShift"));
        out = b;
      } else if (name == "gesture" || name == "pointing") {
        out = gesture(e, name == "pointing");
      } else if (name == "interrupt") {
        checkAttributes(e, {"target"});
        out = behaviour(e, "interrupt");
        out.append_attribute("target") = e.attribute("target").value();
      } else if (name == "required") {
        AVATARA_CHECK(declare(e, timed));
        continue;
      } else if (name == "constraint") {
        continue;  // after every behaviour is known
      } else if (kUnrealisedBehaviours.count(name) || kUnrealisedBehaviours.count(toLower(name))) {
        notRealised(e, "this behaviour is not realised by Avatara; skipped");
      } else {
        writer_.warn(e, "BML element <" + std::string(e.name()) + "> is not a behaviour Avatara knows; skipped");
      }
      if (++behaviours_ > limits::kMaxBmlBehaviours)
        return xml_.error(e, "one behaviour too many: a BML file may have at most " + std::to_string(limits::kMaxBmlBehaviours) +
                                 " behaviours, speeches included (docs/limits.md)");
      if (out) {
        descriptions(e, out);
        timed.push_back({e, out});
      } else if (e.attribute("id")) {
        skipped_.insert(e.attribute("id").value());
      }
    }
    return success();
  }

  Result<xml_node> speech(const xml_node& e) {
    checkAttributes(e, {"lang", "language"});
    std::string language = e.attribute("xml:lang") ? e.attribute("xml:lang").value() : defaultLanguage_;
    // Greta's language="english"; the voice speaks English and Mandarin.
    if (e.attribute("language")) {
      const std::string named = toLower(e.attribute("language").value());
      if (named.rfind("en", 0) == 0) language = "en";
      else if (named.rfind("zh", 0) == 0 || named == "chinese" || named == "mandarin") language = "zh";
      else notRealised(e, "language '" + named + "' is not one the voice speaks (English, Mandarin); spoken as English");
    }
    language = language.substr(0, 2) == "zh" ? "zh" : "en";
    xml_node u = writer_.beginSpeech(language);
    registerId(e, u, true);
    // Prerecorded: the recording is heard in place of the voice, lip-synced from the text.
    if (names_.playsRecordings)
      for (xml_node d : e.children())
        if (d.type() == pugi::node_element && localName(d.name()) == "description" && !u.attribute("recording"))
          if (auto file = recordingIn(d)) u.append_attribute("recording") = file->string().c_str();
    Declared* d = declared_.count(e.attribute("id").value()) ? &declared_[e.attribute("id").value()] : nullptr;
    const std::size_t first = writer_.wordsSpoken();
    bool givenTimes = false;
    std::vector<std::pair<std::string, std::size_t>> syncs;  // id → the word after it
    xml_node text = e.child("text");
    for (xml_node c : e.children())
      if (c.type() == pugi::node_element && localName(c.name()) == "text") text = c;
    auto walk = [&](auto& self, const xml_node& parent) -> void {
      for (xml_node part : parent.children()) {
        if (part.type() == pugi::node_pcdata || part.type() == pugi::node_cdata) {
          writer_.speak(part, part.value());
        } else if (part.type() == pugi::node_element) {
          const std::string_view n = localName(part.name());
          if (n == "sync" || n == "mark" || n == "tm") {  // tm: Greta's time markers
            std::string id = part.attribute("id") ? part.attribute("id").value() : part.attribute("name").value();
            // NVBG names its marks after the speech ("sp1:T0") and refers to them as sp1:T0.
            const std::string own = std::string(e.attribute("id").value()) + ":";
            if (id.size() > own.size() && id.compare(0, own.size(), own) == 0) id.erase(0, own.size());
            if (!id.empty()) syncs.push_back({id, writer_.wordsSpoken()});
            givenTimes = givenTimes || part.attribute("time");
          } else if (n == "description" || n == "text") {
            continue;  // a description is warned about with its behaviour; the text is walked once
          } else {
            writer_.warn(part, "<" + std::string(part.name()) + "> inside speech is not realised; its text is spoken");
            self(self, part);
          }
        }
      }
    };
    // BML 1.0 puts the words in <text>; SmartBody and NVBG straight into <speech>.
    walk(walk, text ? text : e);
    AVATARA_CHECK(writer_.endSpeech(e));
    const std::size_t last = writer_.wordsSpoken();
    if (givenTimes)
      notRealised(e, "the word times its <sync time> give are not followed; the voice's own timing is, and the "
                     "sync points are where its words are heard");
    if (last == first) {
      notRealised(e, "has no words to speak (the text is empty, or only a <description> gives the speech); it takes no time");
      u.append_attribute("empty") = 1;
    }
    for (const auto& [id, word] : syncs) {
      xml_node s = u.append_child("sync-point");
      s.append_attribute("name") = id.c_str();
      if (last == first) continue;
      const bool after = word >= last;
      s.append_attribute("word") = ("w" + std::to_string(after ? last - 1 : word)).c_str();
      s.append_attribute("edge") = after ? "end" : "start";
      if (d) d->points.insert(id);
    }
    return u;
  }

  Result<xml_node> face(const xml_node& e, const std::string& name) {
    checkAttributes(e, {"lexeme", "amount", "au", "side", "type"});
    std::string expression;
    if (e.attribute("au")) {
      int au = 0;
      if (!parseNumber(std::string_view(e.attribute("au").value()), au) || au < 1 || au > 99)
        return xml_.error(e, "attribute 'au' must be a FACS action unit number, got '" + std::string(e.attribute("au").value()) + "'");
      expression = "au" + std::to_string(au);
      const std::string side = toLower(e.attribute("side").value());
      if (!side.empty() && side != "both") notRealised(e, "side '" + side + "' is not realised; this face moves both sides");
    } else {
      // Greta writes <face><lexeme lexeme="..."/></face>.
      std::string lexeme = e.attribute("lexeme").value();
      if (lexeme.empty()) lexeme = e.child("lexeme").attribute("lexeme").value();
      if (lexeme.empty()) {
        notRealised(e, "has no lexeme or au; skipped");
        return xml_node();
      }
      Realisation r = faceLexeme(lexeme, names_.expressions);
      if (!r.note.empty()) notRealised(e, r.note + (r.name.empty() ? "; skipped" : ""));
      if (r.name.empty()) return xml_node();
      expression = r.name;
    }
    AVATARA_TRY(amount, xml_.number(e, "amount", 0.0, limits::kMaxIntensity, 1.0f));
    xml_node b = behaviour(e, "expression");
    b.append_attribute("name") = expression.c_str();
    b.append_attribute("intensity") = amount;
    if (name == "faceShift") b.append_attribute("persistent") = 1;
    return b;
  }

  Result<xml_node> head(const xml_node& e) {
    checkAttributes(e, {"lexeme", "type", "amount", "repetition"});
    const std::string lexeme = e.attribute("lexeme") ? e.attribute("lexeme").value() : e.attribute("type").value();
    Realisation r = headLexeme(lexeme);
    if (!r.note.empty()) notRealised(e, r.note + (r.name.empty() ? "; skipped" : ""));
    if (r.name.empty()) return xml_node();
    AVATARA_TRY(amount, xml_.number(e, "amount", 0.0, 2.0, 1.0f));
    AVATARA_TRY(repetition, xml_.number(e, "repetition", 1.0, 20.0, 0.0f));
    if (repetition > 0 && r.name != "nod" && r.name != "shake") notRealised(e, "repetition is realised on nods and shakes only");
    xml_node b = behaviour(e, "head");
    b.append_attribute("action") = r.name.c_str();
    b.append_attribute("intensity") = amount * r.scale;
    if (repetition > 0) b.append_attribute("repetitions") = int(std::lround(repetition));
    return b;
  }

  Result<xml_node> gaze(const xml_node& e, bool shift) {
    checkAttributes(e, {"target", "influence", "offsetAngle", "offsetDirection"});
    const std::string target = e.attribute("target").value();
    std::string direction = toLower(target);
    std::replace(direction.begin(), direction.end(), '_', '-');
    float intensity = 1.0f;
    const std::string influence = toLower(e.attribute("influence").value());
    if (!influence.empty() && influence != "eyes")
      notRealised(e, "influence '" + std::string(e.attribute("influence").value()) + "' is realised with the eyes only");
    if (e.attribute("offsetDirection")) {
      Realisation r = gazeDirection(e.attribute("offsetDirection").value());
      if (!r.note.empty()) notRealised(e, r.note);
      if (!r.name.empty()) {
        if (!knownGazeTarget(target) && !target.empty())
          notRealised(e, "target '" + target + "' is not an object Avatara knows; the offset is taken from the addressee");
        direction = r.name;
        AVATARA_TRY(angle, xml_.number(e, "offsetAngle", 0.0, 90.0, 20.0f));
        intensity = angle / 20.0f;  // the player's directions are about 20 degrees
      }
    } else if (!knownGazeTarget(target)) {
      notRealised(e, "target '" + target + "' is not an object or direction Avatara knows (addressee, camera, user, left, "
                     "up-right...); skipped");
      return xml_node();
    }
    xml_node b = behaviour(e, "gaze");
    b.append_attribute("target") = direction.c_str();
    b.append_attribute("intensity") = intensity;
    if (shift) b.append_attribute("persistent") = 1;
    return b;
  }

  xml_node gesture(const xml_node& e, bool pointing) {
    checkAttributes(e, {"lexeme", "type", "name", "target", "mode"});
    if (e.attribute("mode")) notRealised(e, "mode '" + std::string(e.attribute("mode").value()) + "' is not chosen; the motion unit's hands are used");
    std::string lexeme = e.attribute("lexeme") ? e.attribute("lexeme").value()
                         : e.attribute("type") ? e.attribute("type").value()
                                               : e.attribute("name").value();
    if (pointing) {
      const std::string target = toLower(e.attribute("target").value());
      lexeme = target == "self" || target == "me" ? "point-self" : "point";
      if (!knownGazeTarget(target) && lexeme == "point")
        notRealised(e, "target '" + std::string(e.attribute("target").value()) + "' is not an object Avatara knows; it points at the addressee");
    }
    Realisation r = gestureLexeme(lexeme, names_.functions);
    if (!r.note.empty()) notRealised(e, r.note + (r.name.empty() ? "; skipped" : ""));
    if (r.name.empty()) return xml_node();
    xml_node b = behaviour(e, "gesture");
    b.append_attribute("function") = r.name.c_str();
    return b;
  }

  // `value` of a sync attribute → its anchor, or nothing (warned) when it names what is not here.
  Result<std::optional<Anchor>> anchorOf(const xml_node& element, const std::string& attribute, std::string_view value) {
    value = trimmed(value);
    const std::string quoted = attribute + "=\"" + std::string(value) + "\"";
    constexpr double kMax = limits::kMaxPerformanceSeconds;
    Anchor a;
    double t = 0;
    if (parseNumber(value, t)) {
      // Before the block's start is allowed (Greta starts a head movement before its speech);
      // the realiser says what it does with it.
      if (std::abs(t) > kMax)
        return xml_.error(element, quoted + ": an absolute time must be within " + std::to_string(int(kMax)) + " s of the block's start");
      a.time = t;
      return std::optional<Anchor>(a);
    }
    std::vector<std::string> parts;
    std::string_view rest = value;
    for (std::size_t colon; (colon = rest.find(':')) != std::string_view::npos;) {
      parts.emplace_back(trimmed(rest.substr(0, colon)));
      rest.remove_prefix(colon + 1);
    }
    parts.emplace_back(trimmed(rest));
    if (parts.size() == 3) {
      if (parts[0] != blockId_) {
        notRealised(element, "cannot resolve " + quoted + ": it refers to block '" + parts[0] +
                                 "'; references between blocks are not realised (use appendAfter)");
        return std::optional<Anchor>();
      }
      parts.erase(parts.begin());
    }
    if (parts.size() != 2 || parts[0].empty())
      return xml_.error(element, quoted + ": a sync reference is a time in seconds or behaviour:syncpoint, "
                                          "optionally with an offset (\"s1:tm1-0.25\", \"g1:stroke+0.3\")");
    a.behaviour = parts[0];
    auto target = declared_.find(a.behaviour);
    if (target == declared_.end() && skipped_.count(a.behaviour)) {
      notRealised(element, "cannot resolve " + quoted + ": behaviour '" + a.behaviour + "' is not realised (see its warning)");
      return std::optional<Anchor>();
    }
    if (target == declared_.end()) {
      notRealised(element, "cannot resolve " + quoted + ": there is no behaviour '" + a.behaviour + "' in block '" + blockId_ + "'");
      return std::optional<Anchor>();
    }
    auto hasPoint = [&](const std::string& p) -> std::optional<std::string> {
      if (target->second.speech) return target->second.points.count(p) ? std::optional<std::string>(p) : std::nullopt;
      return syncPointName(p);
    };
    std::string point = parts[1];
    std::optional<std::string> found = hasPoint(point);
    // The longest point name that exists, the rest an offset: "tm1-0.25", "end+0.3".
    for (std::size_t i = point.size(); !found && i-- > 1;) {
      if (point[i] != '+' && point[i] != '-') continue;
      double offset = 0;
      if (!parseNumber(trimmed(std::string_view(point).substr(i)), offset)) continue;
      if (auto p = hasPoint(std::string(trimmed(std::string_view(point).substr(0, i))))) {
        found = p;
        a.offset = offset;
      }
    }
    if (!found) {
      notRealised(element, "cannot resolve " + quoted + ": behaviour '" + a.behaviour + "' has no sync point '" + point + "'");
      return std::optional<Anchor>();
    }
    if (std::abs(a.offset) > kMax) return xml_.error(element, quoted + ": the offset is out of range");
    a.point = *found;
    return std::optional<Anchor>(a);
  }

  void write(xml_node out, const std::string& point, const Anchor& a, const char* kind, const std::string& where) {
    xml_node c = out.append_child("constraint");
    c.append_attribute("point") = point.c_str();
    c.append_attribute("kind") = kind;
    if (a.time) c.append_attribute("time") = *a.time;
    else c.append_attribute("ref") = a.behaviour.c_str(), c.append_attribute("ref-point") = a.point.c_str();
    c.append_attribute("offset") = a.offset;
    c.append_attribute("where") = where.c_str();
  }

  Status timeAttributes(const xml_node& element, xml_node out) {
    const bool speech = std::string_view(out.name()) == "utterance";
    for (pugi::xml_attribute attr : element.attributes()) {
      auto point = syncPointName(localName(attr.name()));
      if (!point) continue;
      if (speech && *point != "start" && *point != "end") {
        notRealised(element, "a speech's sync points are start, end and its <sync> ids; '" + std::string(attr.name()) + "' is not realised");
        continue;
      }
      AVATARA_TRY(anchor, anchorOf(element, attr.name(), attr.value()));
      if (anchor) write(out, *point, *anchor, "equal", where(element) + ": " + attr.name() + "=\"" + attr.value() + "\"");
    }
    return success();
  }

  // <constraint><synchronize ref><sync ref/>...</synchronize><before ref>...</before>...</constraint>
  Status constraintBlock(const xml_node& constraint) {
    for (xml_node group : constraint.children()) {
      if (group.type() != pugi::node_element) continue;
      const std::string_view kind = localName(group.name());
      if (kind != "synchronize" && kind != "before" && kind != "after") {
        writer_.warn(group, "<" + std::string(group.name()) + "> in a constraint is not realised (synchronize, before and after are)");
        continue;
      }
      std::vector<std::pair<xml_node, Anchor>> syncs;
      for (xml_node s : group.children()) {
        if (s.type() != pugi::node_element || localName(s.name()) != "sync") continue;
        AVATARA_TRY(a, anchorOf(s, "ref", s.attribute("ref").value()));
        if (a) syncs.push_back({s, *a});
      }
      std::optional<Anchor> reference;
      if (group.attribute("ref")) {
        AVATARA_TRY(r, anchorOf(group, "ref", group.attribute("ref").value()));
        if (!r) continue;
        reference = r;
      } else if (kind == "synchronize" && !syncs.empty()) {
        reference = syncs.front().second;
        syncs.erase(syncs.begin());
      } else {
        writer_.warn(group, "<" + std::string(kind) + "> needs a ref to order its syncs against; not realised");
        continue;
      }
      for (auto& [node, a] : syncs) {
        if (a.time) {
          writer_.warn(node, "a constraint's sync must name a behaviour's sync point, not a time; not realised");
          continue;
        }
        // "a:p + c" relates to the reference: a:p = reference - c.
        Anchor anchor = *reference;
        anchor.offset -= a.offset;
        const char* relation = kind == "synchronize" ? "equal" : kind == "before" ? "before" : "after";
        write(declared_.at(a.behaviour).out, a.point, anchor, relation,
              where(node) + ": <" + std::string(kind) + "> " + a.behaviour + ":" + a.point);
      }
    }
    return success();
  }

 public:
  std::string defaultLanguage_ = "en";

 private:
  const XmlFile& xml_;
  xml_node performance_;
  SpeechWriter& writer_;
  const KnownNames& names_;
  std::string blockId_;
  std::map<std::string, Declared> declared_;
  std::set<std::string> skipped_;  // behaviours not realised, which references may still name
  std::size_t behaviours_ = 0;      // in the whole file
};

}  // namespace

Status readBml(const XmlFile& xml, const xml_node& root, xml_node performance, SpeechWriter& writer, const KnownNames& names) {
  performance.append_attribute("timing") = "bml";
  Reader reader(xml, performance, writer, names);
  auto language = [](const xml_node& n, const std::string& fallback) {
    const std::string l = n.attribute("xml:lang") ? n.attribute("xml:lang").value() : n.attribute("lang").value();
    return l.empty() ? fallback : l;
  };
  if (localName(root.name()) == "bml") {
    reader.defaultLanguage_ = language(root, "en");
    return reader.block(root);
  }
  std::size_t blocks = 0;
  for (xml_node child : root.children()) {
    if (child.type() != pugi::node_element) continue;
    if (localName(child.name()) == "bml") {
      reader.defaultLanguage_ = language(child, language(root, "en"));
      AVATARA_CHECK(reader.block(child));
      ++blocks;
    } else if (localName(child.name()) != "participant") {
      writer.warn(child, "<" + std::string(child.name()) + "> is not a BML block; skipped");
    }
  }
  if (blocks == 0) return xml.error(root, "holds no <bml> block");
  return success();
}

}  // namespace avatara::pipeline::bml
