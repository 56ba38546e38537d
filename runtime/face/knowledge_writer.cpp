#include "runtime/face/knowledge_writer.h"

#include <algorithm>

#include <pugixml.hpp>

#include "runtime/core/xml_text.h"

namespace avatara::face {

namespace {

namespace xt = xml_text;

const Expression* find(const std::vector<Expression>& all, const std::string& name) {
  for (const Expression& e : all)
    if (e.name == name) return &e;
  return nullptr;
}

std::string attr(const char* name, const std::string& value) { return std::string(" ") + name + "=\"" + xt::escape(value) + "\""; }

}  // namespace

std::string formatExpression(const Expression& e, const std::vector<Expression>& all, const std::string& indent) {
  std::string out = indent + "<expression" + attr("name", e.name);
  if (const Expression* base = e.base.empty() ? nullptr : find(all, e.base)) {
    ActionUnitWeights scaled;
    for (auto [id, w] : base->actionUnits) scaled[id] = w * e.baseIntensity;
    if (scaled == e.actionUnits) {
      if (e.description != base->description) out += attr("description", e.description);
      return out + attr("base", e.base) + attr("intensity", xt::number(e.baseIntensity)) + "/>\n";
    }
  }
  if (!e.description.empty()) out += attr("description", e.description);
  out += ">";
  for (const auto& [id, w] : e.actionUnits) out += "<au id=\"" + std::to_string(id) + "\"" + attr("intensity", xt::number(w)) + "/>";
  return out + "</expression>\n";
}

std::string formatExpressions(const std::vector<Expression>& expressions) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<expressions version=\"1\">\n";
  for (const Expression& e : expressions) out += formatExpression(e, expressions, "  ");
  return out + "</expressions>\n";
}

std::string mergeExpressions(std::string_view original, const std::vector<Expression>& before,
                             const std::vector<Expression>& after) {
  pugi::xml_document doc;
  if (!doc.load_buffer(original.data(), original.size())) return formatExpressions(after);
  const pugi::xml_node root = doc.document_element();
  const xt::Span rootSpan = xt::elementSpan(original, std::size_t(root.offset_debug()) - 1);
  if (rootSpan.end == rootSpan.begin) return formatExpressions(after);

  std::vector<xt::Edit> edits;
  std::vector<std::string> inFile;
  std::size_t lastEnd = xt::wholeLines(original, {original.rfind("</", rootSpan.end), rootSpan.end}).begin;
  for (pugi::xml_node node : root.children("expression")) {
    const std::string name = node.attribute("name").value();
    inFile.push_back(name);
    const std::size_t open = std::size_t(node.offset_debug()) - 1;
    lastEnd = xt::wholeLines(original, xt::elementSpan(original, open)).end;
    const Expression* was = find(before, name);
    const Expression* now = find(after, name);
    if (!now) {
      edits.push_back(xt::removeElement(original, open));
    } else if (!was || !was->sameAs(*now) || (!now->base.empty() && !find(after, now->base))) {
      // Changed, or based on an expression that is gone: written out with its own units.
      edits.push_back(xt::rewriteElement(original, open, [&](const std::string& indent) { return formatExpression(*now, after, indent); }));
    }
  }
  std::string added;
  for (const Expression& e : after)
    if (std::find(inFile.begin(), inFile.end(), e.name) == inFile.end()) added += formatExpression(e, after, "  ");
  if (!added.empty()) edits.push_back({{lastEnd, lastEnd}, added});
  return xt::applyEdits(original, std::move(edits));
}

std::string formatViseme(const Viseme& v, const std::string& indent) {
  std::string out = indent + "<viseme id=\"" + std::to_string(v.id) + "\"" + attr("name", v.name);
  if (!v.mandarin.empty()) out += attr("mandarin", v.mandarin);
  if (!v.english.empty()) out += attr("english", v.english);
  if (!v.oculus.empty()) out += attr("oculus", v.oculus);
  out += ">\n" + indent + "  ";
  for (const auto& [id, w] : v.actionUnits) out += "<au id=\"" + std::to_string(id) + "\"" + attr("intensity", xt::number(w)) + "/>";
  const auto suffixed = [](const std::string& name, std::string_view suffix) {
    return name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  for (std::size_t i = 0; i < v.channels.size(); ++i) {
    const ChannelValue& c = v.channels[i];
    // x_left followed by x_right at the same value: the pair the reader expanded.
    if (i + 1 < v.channels.size() && suffixed(c.channel, "_left")) {
      const std::string stem = c.channel.substr(0, c.channel.size() - 5);
      const ChannelValue& next = v.channels[i + 1];
      if (next.channel == stem + "_right" && next.value == c.value) {
        out += "<pair" + attr("name", stem) + attr("value", xt::number(c.value)) + "/>";
        ++i;
        continue;
      }
    }
    out += "<channel" + attr("name", c.channel) + attr("value", xt::number(c.value)) + "/>";
  }
  return out + "\n" + indent + "</viseme>\n";
}

std::string formatVisemes(const std::vector<Viseme>& visemes) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<visemes version=\"1\">\n";
  for (const Viseme& v : visemes) out += formatViseme(v, "  ");
  return out + "</visemes>\n";
}

std::string mergeVisemes(std::string_view original, const std::vector<Viseme>& before, const std::vector<Viseme>& after) {
  pugi::xml_document doc;
  if (!doc.load_buffer(original.data(), original.size())) return formatVisemes(after);
  const auto find = [](const std::vector<Viseme>& all, int id) -> const Viseme* {
    for (const Viseme& v : all)
      if (v.id == id) return &v;
    return nullptr;
  };
  std::vector<xt::Edit> edits;
  for (pugi::xml_node node : doc.document_element().children("viseme")) {
    const int id = node.attribute("id").as_int();
    const Viseme* was = find(before, id);
    const Viseme* now = find(after, id);
    if (!now || (was && was->sameAs(*now))) continue;
    edits.push_back(xt::rewriteElement(original, std::size_t(node.offset_debug()) - 1,
                                       [&](const std::string& indent) { return formatViseme(*now, indent); }));
  }
  return xt::applyEdits(original, std::move(edits));
}

}  // namespace avatara::face
