#include "runtime/model/landmark_writer.h"

#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"

#include <fstream>
#include <iterator>

#include <pugixml.hpp>

#include "runtime/core/atomic_file.h"
#include "runtime/core/xml_text.h"

namespace avatara::model {

Status writeLandmarks(const std::filesystem::path& description, const std::vector<Landmark>& landmarks) {
  std::vector<LandmarkPoint> points;
  for (const Landmark& l : landmarks) points.push_back({l.name, xml_text::vec3(l.position)});
  return writeLandmarkPoints(description, points);
}

std::vector<LandmarkPoint> readLandmarkPoints(const std::filesystem::path& description) {
  pugi::xml_document doc;
  std::vector<LandmarkPoint> points;
  if (!doc.load_file(description.c_str())) return points;
  for (const pugi::xpath_node& found : doc.select_nodes("//landmark")) {
    const pugi::xml_node node = found.node();
    const pugi::xml_attribute point = node.attribute("near") ? node.attribute("near") : node.attribute("position");
    points.push_back({node.attribute("name").value(), point.value()});
  }
  return points;
}

Status writeLandmarkPoints(const std::filesystem::path& description, const std::vector<LandmarkPoint>& landmarks) {
  AVATARA_TRY(text, readFileBounded(description, limits::kMaxDescriptionBytes, "an avatar description"));
  pugi::xml_document doc;
  if (!doc.load_buffer(text.data(), text.size())) return errorAt(description.string(), "cannot be re-read");
  std::vector<xml_text::Edit> edits;
  for (const LandmarkPoint& landmark : landmarks) {
    pugi::xml_node node;
    for (const pugi::xpath_node& found : doc.select_nodes("//landmark"))
      if (landmark.name == found.node().attribute("name").value()) node = found.node();
    if (!node) return errorAt(description.string(), "has no <landmark name=\"" + landmark.name + "\"> to move");
    const xml_text::Span tag = xml_text::startTagSpan(text, std::size_t(node.offset_debug()) - 1);
    const char* attribute = node.attribute("near") ? "near" : "position";
    std::string changed = xml_text::withAttribute(std::string_view(text).substr(tag.begin, tag.end - tag.begin), attribute,
                                                  landmark.text);
    if (changed.empty()) return errorAt(description.string(), "the <landmark name=\"" + landmark.name + "\"> cannot be rewritten");
    edits.push_back({tag, std::move(changed)});
  }
  return writeFileAtomically(description, xml_text::applyEdits(text, std::move(edits)));
}

}  // namespace avatara::model
