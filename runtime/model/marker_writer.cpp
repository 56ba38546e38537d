#include "runtime/model/marker_writer.h"

#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"

#include <cstdio>
#include <fstream>

#include <pugixml.hpp>

#include "runtime/core/atomic_file.h"

namespace avatara::model {

namespace fs = std::filesystem;

Status writeSkeletonMarkers(const fs::path& description, const body::Markers& markers) {
  AVATARA_TRY(text, readFileBounded(description, limits::kMaxDescriptionBytes, "an avatar description"));
  pugi::xml_document doc;
  if (!doc.load_buffer(text.data(), text.size())) return errorAt(description.string(), "cannot re-read");
  const pugi::xml_node skeleton = doc.select_node("//skeleton").node();
  if (!skeleton) return errorAt(description.string(), "has no <skeleton> to keep markers in");
  const std::size_t open = std::size_t(skeleton.offset_debug());
  const std::size_t close = text.find("</skeleton>", open);
  if (close == std::string::npos) return errorAt(description.string(), "the <skeleton> must have a closing </skeleton>");
  const std::size_t lineStart = text.rfind('\n', close) + 1;
  const std::string closeIndent = text.substr(lineStart, close - lineStart);
  // The body of the element without its old markers.
  std::string body;
  std::size_t pos = text.find('\n', open) + 1;
  while (pos < lineStart) {
    const std::size_t end = text.find('\n', pos) + 1;
    const std::string line = text.substr(pos, end - pos);
    if (line.find("<marker ") == std::string::npos) body += line;
    pos = end;
  }
  for (const auto& [name, p] : markers) {
    char line[160];
    std::snprintf(line, sizeof line, "%s  <marker name=\"%s\" position=\"%.4f %.4f %.4f\"/>\n", closeIndent.c_str(),
                  name.c_str(), double(p.x), double(p.y), double(p.z));
    body += line;
  }
  const std::size_t bodyStart = text.find('\n', open) + 1;
  const std::string spliced = text.substr(0, bodyStart) + body + text.substr(lineStart);
  return writeFileAtomically(description, spliced);
}

body::Markers readSkeletonMarkers(const fs::path& description) {
  body::Markers markers;
  pugi::xml_document doc;
  if (!doc.load_file(description.c_str())) return markers;
  for (const pugi::xpath_node& found : doc.select_nodes("//skeleton/marker")) {
    glm::vec3 p;
    if (std::sscanf(found.node().attribute("position").value(), "%f %f %f", &p.x, &p.y, &p.z) == 3)
      markers[found.node().attribute("name").value()] = p;
  }
  return markers;
}

}  // namespace avatara::model
