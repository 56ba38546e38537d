#include "runtime/speech/phoneme_map.h"

#include "runtime/core/xml_file.h"

namespace avatara::speech {

std::optional<int> PhonemeMap::visemeOf(const std::string& phoneme) const {
  auto it = visemes.find(phoneme);
  if (it == visemes.end()) return std::nullopt;
  return it->second;
}

Result<PhonemeMap> loadPhonemeMap(const std::filesystem::path& file) {
  AVATARA_TRY(xml, XmlFile::load(file));
  const pugi::xml_node root = xml.root();
  if (std::string_view(root.name()) != "phoneme-map") return xml.error(root, "the root element must be <phoneme-map>");
  AVATARA_CHECK(xml.allowAttributes(root, {"version", "language", "voice"}));
  AVATARA_CHECK(xml.allowChildren(root, {"phoneme"}));
  PhonemeMap map;
  AVATARA_TRY(language, xml.text(root, "language"));
  map.language = language;
  map.voice = xml.text(root, "voice", "");
  for (pugi::xml_node node : root.children("phoneme")) {
    AVATARA_CHECK(xml.allowAttributes(node, {"name", "viseme"}));
    AVATARA_TRY(name, xml.text(node, "name"));
    AVATARA_TRY(viseme, xml.number(node, "viseme"));
    if (viseme != float(int(viseme)) || viseme < 1.0f || viseme > 20.0f)
      return xml.error(node, "attribute 'viseme' must be an integer in 1..20");
    if (!map.visemes.emplace(name, int(viseme)).second) return xml.error(node, "phoneme '" + name + "' is mapped twice");
  }
  return map;
}

}  // namespace avatara::speech
