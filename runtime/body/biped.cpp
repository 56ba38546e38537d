#include "runtime/body/biped.h"

#include <sstream>

#include <glm/geometric.hpp>

#include "runtime/core/xml_file.h"

namespace avatara::body {

Result<BipedTemplate> loadBipedTemplate(const std::filesystem::path& file) {
  AVATARA_TRY(xml, XmlFile::load(file));
  const pugi::xml_node root = xml.root();
  if (std::string_view(root.name()) != "biped") return xml.error(root, "the root element must be <biped>");
  AVATARA_CHECK(xml.allowAttributes(root, {"version"}));
  AVATARA_CHECK(xml.allowChildren(root, {"joint"}));
  BipedTemplate biped;
  biped.file = file;
  for (pugi::xml_node node : root.children("joint")) {
    AVATARA_CHECK(xml.allowAttributes(node, {"name", "parent", "at", "between", "t", "lateral", "end"}));
    BipedJoint joint;
    AVATARA_TRY(name, xml.text(node, "name"));
    joint.name = name;
    joint.parent = xml.text(node, "parent", "");
    joint.at = xml.text(node, "at", "");
    joint.line = xml.lineOf(node);
    joint.end = xml.text(node, "end", "false") == "true";
    for (const auto& other : biped.joints)
      if (other.name == joint.name) return xml.error(node, "the joint '" + name + "' is defined twice");
    if (joint.parent.empty() ? !biped.joints.empty() : true) {
      bool found = false;
      for (const auto& other : biped.joints) found = found || other.name == joint.parent;
      if (!found) return xml.error(node, "the parent '" + joint.parent + "' must be defined above");
    }
    if (joint.at.empty()) {
      AVATARA_TRY(between, xml.text(node, "between"));
      std::istringstream words(between);
      words >> joint.from >> joint.to;
      if (joint.to.empty()) return xml.error(node, "attribute 'between' names two markers");
      AVATARA_TRY(t, xml.number(node, "t"));
      joint.t = t;
    }
    AVATARA_TRY(lateral, xml.number(node, "lateral", 0.0f));
    joint.lateral = lateral;
    biped.joints.push_back(std::move(joint));
  }
  if (biped.joints.empty()) return xml.error(root, "a biped needs joints");
  return biped;
}

Result<Skeleton> fitSkeleton(const BipedTemplate& biped, const Markers& markers) {
  auto marker = [&](const std::string& name, int line) -> Result<glm::vec3> {
    auto it = markers.find(name);
    if (it == markers.end()) return errorAt(biped.file.string(), line, "the avatar has no marker '" + name + "'");
    return it->second;
  };
  Skeleton skeleton;
  std::vector<glm::vec3> world;
  for (const BipedJoint& j : biped.joints) {
    glm::vec3 p(0.0f);
    if (auto own = markers.find(j.name); own != markers.end()) {
      p = own->second;  // a marker named after the joint places it (a finger fitted to the mesh)
    } else if (!j.at.empty()) {
      AVATARA_TRY(at, marker(j.at, j.line));
      p = at;
    } else {
      AVATARA_TRY(a, marker(j.from, j.line));
      AVATARA_TRY(b, marker(j.to, j.line));
      p = glm::mix(a, b, j.t);
      if (j.lateral != 0.0f) {
        // Across the palm: perpendicular to the hand and to the vertical, toward the thumb,
        // which in an A-pose with the palms in points forward on both sides.
        const glm::vec3 hand = b - a;
        glm::vec3 across = glm::cross(hand, glm::vec3(0, 1, 0));
        if (glm::length(across) > 0.0f) across = glm::normalize(across) * (hand.x >= 0.0f ? 1.0f : -1.0f);
        p += across * (j.lateral * glm::length(hand));
      }
    }
    Joint joint;
    joint.name = j.name;
    joint.endSite = j.end;
    joint.parent = -1;
    if (!j.parent.empty()) joint.parent = int(*skeleton.find(j.parent));
    joint.offset = joint.parent < 0 ? p : p - world[std::size_t(joint.parent)];
    world.push_back(p);
    skeleton.joints.push_back(std::move(joint));
  }
  return skeleton;
}

}  // namespace avatara::body
