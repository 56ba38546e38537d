#include "runtime/face/face_knowledge.h"

#include "runtime/face/bound_knowledge.h"

#include <algorithm>
#include <map>
#include <set>

#include "runtime/core/xml_file.h"

namespace avatara::face {

namespace {

using pugi::xml_node;

Result<int> readId(const XmlFile& xml, xml_node node, const char* attribute, int lo, int hi) {
  AVATARA_TRY(value, xml.number(node, attribute));
  if (value != float(int(value)) || value < float(lo) || value > float(hi))
    return xml.error(node, std::string("attribute '") + attribute + "' must be an integer in " + std::to_string(lo) +
                               ".." + std::to_string(hi));
  return int(value);
}

// <channel name="x" value="v"/> sets one channel; <pair name="x" value="v"/> sets x_left and
// x_right alike, since most muscles act in symmetric pairs.
Status readChannels(const XmlFile& xml, xml_node node, std::vector<ChannelValue>& out) {
  for (xml_node c : node.children()) {
    const std::string_view kind = c.name();
    if (kind != "channel" && kind != "pair") continue;
    AVATARA_CHECK(xml.allowAttributes(c, {"name", "value"}));
    AVATARA_CHECK(xml.allowChildren(c, {}));
    AVATARA_TRY(name, xml.text(c, "name"));
    AVATARA_TRY(value, xml.number(c, "value"));
    const int line = xml.lineOf(c);
    if (kind == "pair") {
      out.push_back({name + "_left", value, line});
      out.push_back({name + "_right", value, line});
    } else {
      out.push_back({name, value, line});
    }
  }
  return success();
}

// The strongest an action unit may be in an expression: full (1), or exaggerated up to half
// again, as a base expression scaled by 1.5 makes it.
constexpr float kMaxActionUnitIntensity = 1.5f;

// An element's own <au>s, added to what a base gave. Each AU once per element: two would add
// up silently to what neither says.
Status readActionUnitRefs(const XmlFile& xml, xml_node node, ActionUnitWeights& out) {
  std::set<int> given;
  for (xml_node au : node.children("au")) {
    AVATARA_CHECK(xml.allowAttributes(au, {"id", "intensity"}));
    AVATARA_CHECK(xml.allowChildren(au, {}));
    AVATARA_TRY(id, readId(xml, au, "id", 1, 99));
    if (!given.insert(id).second) return xml.error(au, "AU" + std::to_string(id) + " is given twice; give it once");
    AVATARA_TRY(intensity, xml.number(au, "intensity", 0.0, kMaxActionUnitIntensity, 1.0f));
    out[id] += intensity;
    if (out[id] > kMaxActionUnitIntensity)
      return xml.error(au, "AU" + std::to_string(id) + " comes to " + std::to_string(out[id]) + " with its base's; at most 1.5");
  }
  return success();
}

Result<XmlFile> openRoot(const std::filesystem::path& file, const char* root) {
  AVATARA_TRY(xml, XmlFile::load(file));
  if (std::string_view(xml.root().name()) != root)
    return xml.error(xml.root(), std::string("the root element must be <") + root + ">");
  AVATARA_TRY(version, xml.number(xml.root(), "version", 1.0f));
  if (version != 1.0f) return xml.error(xml.root(), "version " + std::to_string(int(version)) + " is not supported (expected 1)");
  return xml;
}

Status readActionUnits(const std::filesystem::path& file, FaceKnowledge& kb) {
  AVATARA_TRY(xml, openRoot(file, "action-units"));
  AVATARA_CHECK(xml.allowAttributes(xml.root(), {"version"}));
  AVATARA_CHECK(xml.allowChildren(xml.root(), {"au"}));
  for (xml_node node : xml.root().children("au")) {
    AVATARA_CHECK(xml.allowAttributes(node, {"id", "name"}));
    AVATARA_CHECK(xml.allowChildren(node, {"channel", "pair"}));
    ActionUnit au;
    AVATARA_TRY(id, readId(xml, node, "id", 1, 99));
    if (kb.findActionUnit(id)) return xml.error(node, "AU" + std::to_string(id) + " is defined twice");
    au.id = id;
    au.name = xml.text(node, "name", "");
    AVATARA_CHECK(readChannels(xml, node, au.channels));
    if (au.channels.empty()) return xml.error(node, "needs at least one <channel> or <pair>");
    kb.actionUnits.push_back(std::move(au));
  }
  return success();
}

Status readExpressions(const std::filesystem::path& file, FaceKnowledge& kb) {
  AVATARA_TRY(xml, openRoot(file, "expressions"));
  AVATARA_CHECK(xml.allowAttributes(xml.root(), {"version"}));
  AVATARA_CHECK(xml.allowChildren(xml.root(), {"expression"}));
  // Names seen so far, for duplicates and bases in log time (a knowledge base may be large).
  std::map<std::string, std::size_t> byName;
  for (const Expression& e : kb.expressions) byName.emplace(e.name, &e - kb.expressions.data());
  for (xml_node node : xml.root().children("expression")) {
    // An expression is either a list of AUs, or another expression at an intensity
    // (anger_mild = anger at 0.4).
    AVATARA_CHECK(xml.allowAttributes(node, {"name", "description", "base", "intensity"}));
    AVATARA_CHECK(xml.allowChildren(node, {"au"}));
    Expression e;
    AVATARA_TRY(name, xml.text(node, "name"));
    if (byName.count(name)) return xml.error(node, "expression '" + name + "' is defined twice");
    e.name = name;
    e.description = xml.text(node, "description", "");
    e.line = xml.lineOf(node);
    if (node.attribute("base")) {
      const std::string baseName = node.attribute("base").value();
      const auto found = byName.find(baseName);
      const Expression* base = found == byName.end() ? nullptr : &kb.expressions[found->second];
      if (!base) return xml.error(node, "base expression '" + baseName + "' is not defined above");
      AVATARA_TRY(intensity, xml.number(node, "intensity"));
      if (intensity < 0.0f || intensity > 1.5f) return xml.error(node, "attribute 'intensity' must be in [0, 1.5]");
      for (auto [id, w] : base->actionUnits) e.actionUnits[id] = w * intensity;
      e.base = baseName;
      e.baseIntensity = intensity;
      if (e.description.empty()) e.description = base->description;
    }
    AVATARA_CHECK(readActionUnitRefs(xml, node, e.actionUnits));
    if (e.actionUnits.empty()) return xml.error(node, "needs at least one <au> or a base");
    byName.emplace(e.name, kb.expressions.size());
    kb.expressions.push_back(std::move(e));
  }
  return success();
}

Status readVisemes(const std::filesystem::path& file, FaceKnowledge& kb) {
  AVATARA_TRY(xml, openRoot(file, "visemes"));
  AVATARA_CHECK(xml.allowAttributes(xml.root(), {"version"}));
  AVATARA_CHECK(xml.allowChildren(xml.root(), {"viseme"}));
  for (xml_node node : xml.root().children("viseme")) {
    AVATARA_CHECK(xml.allowAttributes(node, {"id", "name", "mandarin", "english", "oculus"}));
    AVATARA_CHECK(xml.allowChildren(node, {"au", "channel", "pair"}));
    Viseme v;
    AVATARA_TRY(id, readId(xml, node, "id", 1, 20));
    if (kb.findViseme(id)) return xml.error(node, "viseme " + std::to_string(id) + " is defined twice");
    v.id = id;
    AVATARA_TRY(name, xml.text(node, "name"));
    v.name = name;
    v.mandarin = xml.text(node, "mandarin", "");
    v.english = xml.text(node, "english", "");
    v.oculus = xml.text(node, "oculus", "");
    v.line = xml.lineOf(node);
    AVATARA_CHECK(readActionUnitRefs(xml, node, v.actionUnits));
    AVATARA_CHECK(readChannels(xml, node, v.channels));
    kb.visemes.push_back(std::move(v));
  }
  for (int id = 1; id <= 20; ++id)
    if (!kb.findViseme(id))
      return errorAt(file.string(), "viseme " + std::to_string(id) + " is missing (the table has 20)");
  return success();
}

}  // namespace

const ActionUnit* FaceKnowledge::findActionUnit(int id) const {
  for (const auto& au : actionUnits)
    if (au.id == id) return &au;
  return nullptr;
}

const Expression* FaceKnowledge::findExpression(const std::string& name) const {
  for (const auto& e : expressions)
    if (e.name == name) return &e;
  return nullptr;
}

const Viseme* FaceKnowledge::findViseme(int id) const {
  for (const auto& v : visemes)
    if (v.id == id) return &v;
  return nullptr;
}

Result<FaceKnowledge> loadFaceKnowledge(const std::filesystem::path& actionUnits,
                                        const std::filesystem::path& expressions,
                                        const std::filesystem::path& visemes) {
  FaceKnowledge kb;
  kb.actionUnitFile = actionUnits;
  kb.expressionFile = expressions;
  kb.visemeFile = visemes;
  AVATARA_CHECK(readActionUnits(actionUnits, kb));
  AVATARA_CHECK(readExpressions(expressions, kb));
  AVATARA_CHECK(readVisemes(visemes, kb));
  return kb;
}

Status checkAgainst(const FaceKnowledge& kb, const FaceRig& rig) {
  AVATARA_TRY(bound, BoundKnowledge::bind(kb, rig));
  (void)bound;
  return success();
}

}  // namespace avatara::face
