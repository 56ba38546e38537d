#include "runtime/pipeline/stages.h"

#include <map>
#include <sstream>

#include "runtime/core/xml_file.h"
#include "runtime/pipeline/stage_support.h"

namespace avatara::pipeline {

namespace {

using pugi::xml_node;

struct Rule {
  std::vector<std::string> words;
  bool emphasis = false, question = false;
  std::string type, name, function, action;
  float intensity = 0.5f;
};

class RecommendStage final : public NamedStage {
 public:
  explicit RecommendStage(std::map<std::string, std::vector<Rule>> rules) : NamedStage("recommend"), rules_(std::move(rules)) {}

  Status process(Job& job) override {
    for (xml_node u : job.tree->child("performance").children("utterance")) {
      auto it = rules_.find(u.attribute("lang").value());
      if (it == rules_.end()) continue;
      // Words that already carry a behaviour of a type are left to the script's author.
      std::map<std::string, std::vector<std::string>> taken;
      for (xml_node b : u.children("behaviour"))
        for (const char* a : {"start", "stroke"})
          if (b.attribute(a)) taken[b.attribute(a).value()].push_back(b.attribute("type").value());
      std::vector<xml_node> words;
      std::map<std::string, std::size_t> indexOf;
      for (xml_node w : u.children("word")) {
        indexOf[w.attribute("id").value()] = words.size();
        words.push_back(w);
      }
      // One gesture of a function is enough within a few words ("good morning" greets once).
      std::map<std::string, std::size_t> lastGesture;
      for (xml_node b : u.children("behaviour"))
        if (std::string_view(b.attribute("type").value()) == "gesture" && indexOf.count(b.attribute("stroke").value()))
          lastGesture[b.attribute("function").value()] = indexOf[b.attribute("stroke").value()];
      auto recentlyGestured = [&](const std::string& function, std::size_t i) {
        auto last = lastGesture.find(function);
        return last != lastGesture.end() && (i >= last->second ? i - last->second : last->second - i) <= 3;
      };
      for (std::size_t i = 0; i < words.size(); ++i) {
        const std::string id = words[i].attribute("id").value();
        const std::string text = toLower(words[i].attribute("text").value());
        for (const Rule& r : it->second) {
          const bool matches = (!r.words.empty() && std::find(r.words.begin(), r.words.end(), text) != r.words.end()) ||
                               (r.emphasis && words[i].attribute("emphasis")) || (r.question && words[i].attribute("question"));
          if (!matches) continue;
          auto& types = taken[id];
          if (std::find(types.begin(), types.end(), r.type) != types.end()) continue;
          if (r.type == "gesture" && recentlyGestured(r.function, i)) continue;
          types.push_back(r.type);
          if (r.type == "gesture") lastGesture[r.function] = i;
          xml_node b = u.append_child("behaviour");
          b.append_attribute("type") = r.type.c_str();
          b.append_attribute("recommended") = 1;
          if (r.type == "gesture") {
            b.append_attribute("function") = r.function.c_str();
            b.append_attribute("stroke") = id.c_str();
          } else if (r.type == "head") {
            b.append_attribute("action") = r.action.c_str();
            b.append_attribute("start") = id.c_str();
          } else if (r.type == "expression") {
            b.append_attribute("name") = r.name.c_str();
            b.append_attribute("intensity") = r.intensity;
            b.append_attribute("start") = id.c_str();
            b.append_attribute("end") = id.c_str();
          }
        }
      }
    }
    return success();
  }

 private:
  std::map<std::string, std::vector<Rule>> rules_;
};

Result<std::vector<Rule>> loadRules(const std::filesystem::path& file) {
  AVATARA_TRY(xml, XmlFile::load(file));
  if (std::string_view(xml.root().name()) != "behaviour-rules") return xml.error(xml.root(), "the root element must be <behaviour-rules>");
  AVATARA_CHECK(xml.allowChildren(xml.root(), {"rule"}));
  std::vector<Rule> rules;
  for (xml_node node : xml.root().children("rule")) {
    AVATARA_CHECK(xml.allowAttributes(node, {"words", "emphasis", "question", "behaviour", "name", "function", "action", "intensity"}));
    Rule r;
    std::istringstream words(node.attribute("words").value());
    for (std::string w; words >> w;) r.words.push_back(toLower(w));
    r.emphasis = std::string_view(node.attribute("emphasis").value()) == "true";
    r.question = std::string_view(node.attribute("question").value()) == "true";
    AVATARA_TRY(type, xml.text(node, "behaviour"));
    if (type != "gesture" && type != "head" && type != "expression")
      return xml.error(node, "attribute 'behaviour' must be gesture, head or expression");
    r.type = type;
    r.name = xml.text(node, "name", "");
    r.function = xml.text(node, "function", "");
    r.action = xml.text(node, "action", "nod");
    AVATARA_TRY(intensity, xml.number(node, "intensity", 0.5f));
    r.intensity = intensity;
    if (r.words.empty() && !r.emphasis && !r.question) return xml.error(node, "a rule needs words, emphasis=\"true\" or question=\"true\"");
    rules.push_back(std::move(r));
  }
  return rules;
}

}  // namespace

Result<std::unique_ptr<PipelineStage>> makeRecommendStage(const StageContext& context, const pugi::xml_node&) {
  std::map<std::string, std::vector<Rule>> rules;
  for (const auto& [language, file] : context.behaviourRules) {
    AVATARA_TRY(loaded, loadRules(file));
    rules[language] = std::move(loaded);
  }
  return std::unique_ptr<PipelineStage>(new RecommendStage(std::move(rules)));
}

}  // namespace avatara::pipeline
