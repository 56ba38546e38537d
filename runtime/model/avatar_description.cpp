#include "runtime/model/avatar_description.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

#include <glm/geometric.hpp>

#include "runtime/core/xml_file.h"
#include "runtime/body/biped.h"
#include "runtime/body/rig.h"
#include "runtime/geometry/hair.h"
#include "runtime/geometry/scarf.h"
#include "runtime/geometry/shell.h"
#include "runtime/io/mesh_importer.h"
#include "runtime/io/native_scene.h"
#include "runtime/model/region_reader.h"

namespace avatara::model {

namespace {

namespace fs = std::filesystem;
using pugi::xml_node;

std::optional<float> metresPerUnit(const std::string& units) {
  static const std::map<std::string, float> table = {
      {"metre", 1.0f}, {"meter", 1.0f}, {"centimetre", 0.01f}, {"centimeter", 0.01f},
      {"millimetre", 0.001f}, {"millimeter", 0.001f}, {"decimetre", 0.1f}, {"inch", 0.0254f}};
  auto it = table.find(units);
  if (it == table.end()) return std::nullopt;
  return it->second;
}

class DescriptionReader {
 public:
  DescriptionReader(const XmlFile& xml, const io::MeshImporter& importer, const DataSearchPath& searchPath)
      : xml_(xml), importer_(importer), searchPath_(searchPath) {}

  Result<Avatar> read() {
    const xml_node root = xml_.root();
    if (std::string_view(root.name()) != "avatar")
      return xml_.error(root, "the root element must be <avatar>");
    AVATARA_CHECK(xml_.allowAttributes(root, {"name", "version", "units", "up", "forward"}));
    AVATARA_CHECK(xml_.allowChildren(root, {"materials", "part"}));

    AVATARA_TRY(version, xml_.number(root, "version", float(kAvatarDescriptionVersion)));
    if (version != float(kAvatarDescriptionVersion))
      return xml_.error(root, "version " + std::to_string(int(version)) + " is not supported (expected " +
                                  std::to_string(kAvatarDescriptionVersion) + ")");
    avatar_.description = xml_.path();
    avatar_.name = xml_.text(root, "name", xml_.path().stem().string());
    avatar_.units = xml_.text(root, "units", "metre");
    auto scale = metresPerUnit(avatar_.units);
    if (!scale)
      return xml_.error(root, "attribute 'units' must be metre, centimetre, millimetre, decimetre or inch, got '" +
                                  avatar_.units + "'");
    avatar_.metresPerUnit = *scale;
    // The renderer's cameras and the face's rotators assume a Y-up, +Z-facing avatar; say so
    // rather than render a lying figure.
    if (xml_.text(root, "up", "+y") != "+y")
      return xml_.error(root, "attribute 'up' must be '+y' (convert the mesh to Y up)");
    if (xml_.text(root, "forward", "+z") != "+z")
      return xml_.error(root, "attribute 'forward' must be '+z' (the avatar faces +z)");

    for (xml_node materials : root.children("materials")) AVATARA_CHECK(readMaterials(materials));

    // Meshes first, in every part, so that a region or landmark of one part (the head) may
    // refer to a mesh another part owns (the body's skin).
    std::set<std::string> partNames;
    for (xml_node partNode : root.children("part")) {
      AVATARA_CHECK(xml_.allowAttributes(partNode, {"name", "kind"}));
      AVATARA_CHECK(xml_.allowChildren(partNode, {"mesh", "garment", "hair", "scarf", "region", "landmark", "face", "skeleton", "phonemes", "behaviour-rules", "reading", "viseme-classifier"}));
      Part part;
      AVATARA_TRY(name, xml_.text(partNode, "name"));
      if (!partNames.insert(name).second) return xml_.error(partNode, "a part named '" + name + "' already exists");
      AVATARA_TRY(kindText, xml_.text(partNode, "kind"));
      auto kind = partKindFromString(kindText);
      if (!kind) return xml_.error(partNode, "attribute 'kind' must be head, body or accessory, got '" + kindText + "'");
      part.name = name;
      part.kind = *kind;
      for (xml_node faceNode : partNode.children("face")) {
        if (!part.motion.face.empty()) return xml_.error(faceNode, "a part has at most one <face>");
        AVATARA_TRY(files, readFace(faceNode));
        part.motion.face = std::move(files);
      }
      // Per-language speech knowledge: <phonemes> maps, <behaviour-rules> and <reading>
      // dictionaries (how a language's script is read aloud).
      for (xml_node node : partNode.children()) {
        const std::string_view element = node.name();
        if (element != "phonemes" && element != "behaviour-rules" && element != "reading" && element != "viseme-classifier") continue;
        const bool reading = element == "reading";
        AVATARA_CHECK(reading                  ? xml_.allowAttributes(node, {"language", "src", "words"})
                      : element == "phonemes" ? xml_.allowAttributes(node, {"language", "src", "alphabet"})
                                              : xml_.allowAttributes(node, {"language", "src"}));
        AVATARA_CHECK(xml_.allowChildren(node, {}));
        AVATARA_TRY(language, xml_.text(node, "language"));
        AVATARA_TRY(src, xml_.text(node, "src"));
        auto file = searchPath_.resolve(src, xml_.path());
        if (!file) return xml_.error(node, file.error().message);
        bool added = false;
        if (reading) {
          speech::ReadingFiles files{*file, {}};
          if (node.attribute("words")) {
            AVATARA_TRY(words, xml_.text(node, "words"));
            auto wordFile = searchPath_.resolve(words, xml_.path());
            if (!wordFile) return xml_.error(node, wordFile.error().message);
            files.words = *wordFile;
          }
          added = part.motion.readings.emplace(language, std::move(files)).second;
        } else {
          // alphabet="arpabet": the phones a speech recogniser reports (recorded speech), kept
          // apart from the TTS's mnemonics, which can be the same letters for other sounds.
          const std::string alphabet = xml_.text(node, "alphabet", "espeak");
          if (alphabet != "espeak" && alphabet != "arpabet")
            return xml_.error(node, "attribute 'alphabet' must be espeak or arpabet, got '" + alphabet + "'");
          auto& table = element == "behaviour-rules"     ? part.motion.behaviourRules
                        : element == "viseme-classifier" ? part.motion.visemeClassifiers
                        : alphabet == "arpabet"          ? part.motion.recognizerPhonemeMaps
                                                         : part.motion.phonemeMaps;
          added = table.emplace(language, *file).second;
        }
        if (!added) return xml_.error(node, "a file for language '" + language + "' is already given");
      }
      for (xml_node meshNode : partNode.children("mesh")) {
        AVATARA_TRY(mesh, readMesh(meshNode));
        part.geometry.meshes.push_back(std::move(mesh));
      }
      avatar_.parts.push_back(std::move(part));
      // Garments are made from meshes already read (the body's skin, in this part or before).
      for (xml_node garmentNode : partNode.children("garment")) {
        AVATARA_TRY(garment, readGarment(garmentNode));
        avatar_.parts.back().geometry.meshes.push_back(std::move(garment));
      }
      // Hair grows from a region of a mesh read before it (the scalp of the skin).
      for (xml_node hairNode : partNode.children("hair")) {
        DynamicMesh dynamics;
        AVATARA_TRY(hair, readHair(hairNode, dynamics));
        avatar_.parts.back().geometry.meshes.push_back(std::move(hair));
        avatar_.parts.back().motion.dynamics.push_back(std::move(dynamics));
      }
      // A scarf is wound on a mesh read before it (the skin) and skinned with it.
      for (xml_node scarfNode : partNode.children("scarf")) {
        DynamicMesh dynamics;
        AVATARA_TRY(scarf, readScarf(scarfNode, dynamics));
        avatar_.parts.back().geometry.meshes.push_back(std::move(scarf));
        avatar_.parts.back().motion.dynamics.push_back(std::move(dynamics));
      }
    }
    if (avatar_.parts.empty()) return xml_.error(root, "an avatar needs at least one <part>");

    std::size_t index = 0;
    for (xml_node partNode : root.children("part")) {
      Part& part = avatar_.parts[index++];
      for (xml_node regionNode : partNode.children("region")) {
        AVATARA_TRY(region, readRegion(regionNode));
        if (!region.material.empty()) part.render.paintedRegions.push_back(region.id);
        part.geometry.regions.push_back(std::move(region));
      }
      for (xml_node landmarkNode : partNode.children("landmark")) {
        AVATARA_TRY(landmark, readLandmark(landmarkNode));
        part.geometry.landmarks.push_back(std::move(landmark));
      }
      for (xml_node skeletonNode : partNode.children("skeleton")) {
        if (part.motion.rig) return xml_.error(skeletonNode, "a part has at most one <skeleton>");
        AVATARA_CHECK(readSkeleton(skeletonNode, part.motion));
      }
    }
    return std::move(avatar_);
  }

 private:
  Status readMaterials(xml_node node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {}));
    AVATARA_CHECK(xml_.allowChildren(node, {"material"}));
    for (xml_node m : node.children("material")) {
      AVATARA_CHECK(xml_.allowAttributes(m, {"id", "diffuse", "specular", "shininess", "wrap", "occlusion", "texture", "hue", "saturation"}));
      AVATARA_CHECK(xml_.allowChildren(m, {}));
      Material material;
      AVATARA_TRY(id, xml_.text(m, "id"));
      if (avatar_.findMaterial(id)) return xml_.error(m, "a material with id '" + id + "' already exists");
      material.id = id;
      AVATARA_TRY(diffuse, xml_.vec3(m, "diffuse", material.diffuse));
      AVATARA_TRY(specular, xml_.vec3(m, "specular", material.specular));
      AVATARA_TRY(shininess, xml_.number(m, "shininess", material.shininess));
      AVATARA_TRY(wrap, xml_.number(m, "wrap", material.wrap));
      if (shininess <= 0.0f) return xml_.error(m, "attribute 'shininess' must be positive");
      if (wrap < 0.0f || wrap > 1.0f) return xml_.error(m, "attribute 'wrap' must be in [0, 1]");
      AVATARA_TRY(occlusion, xml_.number(m, "occlusion", material.occlusion));
      if (occlusion < 0.0f || occlusion > 1.0f) return xml_.error(m, "attribute 'occlusion' must be in [0, 1]");
      material.occlusion = occlusion;
      AVATARA_CHECK(readGrade(m, material));
      material.diffuse = diffuse;
      material.specular = specular;
      material.shininess = shininess;
      material.wrap = wrap;
      if (m.attribute("texture")) {
        auto file = searchPath_.resolve(m.attribute("texture").value(), xml_.path());
        if (!file) return xml_.error(m, file.error().message);
        material.diffuseMap.name = m.attribute("texture").value();
        material.diffuseMap.file = *file;
      }
      avatar_.materials.push_back(std::move(material));
    }
    return success();
  }

  Result<FaceFiles> readFace(xml_node node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"muscles", "action-units", "expressions", "visemes"}));
    AVATARA_CHECK(xml_.allowChildren(node, {}));
    FaceFiles files;
    const std::pair<const char*, fs::path*> entries[] = {{"muscles", &files.muscles},
                                                         {"action-units", &files.actionUnits},
                                                         {"expressions", &files.expressions},
                                                         {"visemes", &files.visemes}};
    for (auto [attribute, target] : entries) {
      AVATARA_TRY(name, xml_.text(node, attribute));
      auto file = searchPath_.resolve(name, xml_.path());
      if (!file) return xml_.error(node, file.error().message);
      *target = *file;
    }
    return files;
  }

  // <skeleton template="biped.xml" joint-maps="maps.xml" mesh="skin"> with <attach> and
  // optional <marker>s; without markers they are estimated from the mesh.
  Status readSkeleton(xml_node node, MotionModel& motion) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"template", "joint-maps", "mesh"}));
    AVATARA_CHECK(xml_.allowChildren(node, {"attach", "marker"}));
    AVATARA_TRY(templateName, xml_.text(node, "template"));
    auto templateFile = searchPath_.resolve(templateName, xml_.path());
    if (!templateFile) return xml_.error(node, templateFile.error().message);
    auto biped = body::loadBipedTemplate(*templateFile);
    if (!biped) return xml_.error(node, biped.error().message);
    motion.bipedTemplate = *templateFile;
    if (node.attribute("joint-maps")) {
      auto maps = searchPath_.resolve(node.attribute("joint-maps").value(), xml_.path());
      if (!maps) return xml_.error(node, maps.error().message);
      motion.jointMaps = *maps;
    }
    AVATARA_TRY(meshId, xml_.text(node, "mesh"));
    const MeshInstance* mesh = avatar_.findMesh(meshId);
    if (!mesh) return xml_.error(node, "no mesh with id '" + meshId + "'");

    body::Markers markers;
    for (xml_node m : node.children("marker")) {
      AVATARA_CHECK(xml_.allowAttributes(m, {"name", "position"}));
      AVATARA_TRY(name, xml_.text(m, "name"));
      AVATARA_TRY(position, xml_.vec3(m, "position"));
      if (!markers.emplace(name, position).second) return xml_.error(m, "the marker '" + name + "' is given twice");
    }
    auto rig = body::buildRig(*biped, meshId, mesh->mesh, markers.empty() ? nullptr : &markers);
    if (!rig) return xml_.error(node, rig.error().message);
    for (xml_node a : node.children("attach")) {
      AVATARA_CHECK(xml_.allowAttributes(a, {"mesh", "joint", "eyes"}));
      AVATARA_TRY(attached, xml_.text(a, "mesh"));
      AVATARA_TRY(jointName, xml_.text(a, "joint"));
      if (!avatar_.findMesh(attached)) return xml_.error(a, "no mesh with id '" + attached + "'");
      const auto joint = rig->skeleton.find(jointName);
      if (!joint) return xml_.error(a, "the skeleton has no joint '" + jointName + "'");
      const std::string eyes = xml_.text(a, "eyes", "false");
      if (eyes != "true" && eyes != "false") return xml_.error(a, "attribute 'eyes' must be true or false");
      rig->attachments.push_back({attached, *joint, eyes == "true"});
    }
    body::lockEyeSockets(*rig, mesh->mesh.positions, [&](const std::string& id) {
      return std::span<const glm::vec3>(avatar_.findMesh(id)->mesh.positions);
    });
    for (const auto& [garment, shell] : shells_)
      if (shell.first == meshId) rig->shells.push_back({garment, shell.second, {}});
    body::weightShells(*rig);
    motion.rig = std::make_shared<const body::Rig>(std::move(rig).value());
    return success();
  }

  Result<const io::ImportedScene*> importFile(xml_node node, const std::string& src) {
    auto file = searchPath_.resolve(src, xml_.path());
    if (!file) return xml_.error(node, file.error().message);
    const std::string key = fs::weakly_canonical(*file).string();
    auto it = scenes_.find(key);
    if (it == scenes_.end()) {
      // Avatara's own mesh files (a package's) need no importer.
      auto scene = io::isNativeScene(*file) ? io::readNativeScene(*file) : importer_.read(*file);
      if (!scene) return xml_.error(node, scene.error().message);
      it = scenes_.emplace(key, std::move(scene).value()).first;
    }
    return &it->second;
  }

  // hue="degrees" saturation="scale": a colour grade of a material's texture.
  Status readGrade(xml_node node, Material& material) {
    AVATARA_TRY(hue, xml_.number(node, "hue", material.hue));
    AVATARA_TRY(saturation, xml_.number(node, "saturation", material.saturation));
    if (hue < -180.0f || hue > 180.0f) return xml_.error(node, "attribute 'hue' must be in [-180, 180] (degrees)");
    if (saturation < 0.0f || saturation > 4.0f) return xml_.error(node, "attribute 'saturation' must be in [0, 4]");
    material.hue = hue, material.saturation = saturation;
    return success();
  }

  Result<MeshInstance> readMesh(xml_node node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"id", "src", "object", "material", "hue", "saturation"}));
    AVATARA_CHECK(xml_.allowChildren(node, {}));
    AVATARA_TRY(id, xml_.text(node, "id"));
    if (!meshIds_.insert(id).second) return xml_.error(node, "a mesh with id '" + id + "' already exists");
    AVATARA_TRY(src, xml_.text(node, "src"));
    AVATARA_TRY(scene, importFile(node, src));

    const io::ImportedMesh* chosen = nullptr;
    const std::string object = xml_.text(node, "object", "");
    std::string names;
    for (const io::ImportedMesh& m : scene->meshes) {
      names += (names.empty() ? "" : ", ") + m.mesh.name;
      if (object.empty() ? scene->meshes.size() == 1 : m.mesh.name == object) chosen = &m;
    }
    if (!chosen) {
      if (object.empty())
        return xml_.error(node, "'" + src + "' holds several objects; choose one with object=\"...\" (" + names + ")");
      return xml_.error(node, "'" + src + "' has no object '" + object + "' (it has " + names + ")");
    }

    MeshInstance instance;
    instance.id = id;
    instance.source = scene->file;
    instance.mesh = chosen->mesh;
    if (node.attribute("material")) {
      instance.material = node.attribute("material").value();
      if (!avatar_.findMaterial(instance.material))
        return xml_.error(node, "no material with id '" + instance.material + "' in <materials>");
      if (node.attribute("hue") || node.attribute("saturation"))
        return xml_.error(node, "hue and saturation grade the material a mesh keeps from its file; with material=\"...\" give them on that <material>");
    } else {
      instance.material = adoptFileMaterial(*scene, chosen->material);
      if (node.attribute("hue") || node.attribute("saturation")) {
        // A graded copy for this mesh alone: another mesh may keep the file's material as it is.
        const Material* adopted = avatar_.findMaterial(instance.material);
        if (!adopted) return xml_.error(node, "hue and saturation need a material, and '" + src + "' gives this object none");
        Material graded = *adopted;
        graded.id = instance.material + "-" + id;
        AVATARA_CHECK(readGrade(node, graded));
        instance.material = graded.id;
        avatar_.materials.push_back(std::move(graded));
      }
    }
    return instance;
  }

  // <garment id mesh material offset> with region shapes: a shell over the region of `mesh`,
  // pushed out by `offset` metres, skinned with that mesh's weights if a skeleton skins it.
  // What a mesh made from a region of another names (a garment, hair): its id, new among
  // meshes; the mesh it is made from, given before it; its material; and the region's weight at
  // every vertex of that mesh, from the region shapes it holds.
  struct DerivedMesh {
    std::string id, material;
    const MeshInstance* from = nullptr;
    std::vector<float> weights;

    // What was made of `from`, as a mesh of its own under this id and material.
    MeshInstance instance(geometry::Mesh mesh) const {
      MeshInstance made;
      made.id = id;
      made.source = from->source;
      made.mesh = std::move(mesh);
      made.material = material;
      return made;
    }
  };
  // Its id, material and the mesh it is made from, without the region (a scarf has none).
  Result<DerivedMesh> readMadeFrom(xml_node node, const char* madeHow) {
    DerivedMesh d;
    AVATARA_TRY(id, xml_.text(node, "id"));
    if (!meshIds_.insert(id).second) return xml_.error(node, "a mesh with id '" + id + "' already exists");
    AVATARA_TRY(meshId, xml_.text(node, "mesh"));
    d.from = avatar_.findMesh(meshId);
    if (!d.from) return xml_.error(node, "no mesh with id '" + meshId + "' (" + madeHow + " a mesh given before it)");
    AVATARA_TRY(material, xml_.text(node, "material"));
    if (!avatar_.findMaterial(material)) return xml_.error(node, "no material with id '" + material + "' in <materials>");
    d.id = std::move(id);
    d.material = std::move(material);
    return d;
  }

  Result<DerivedMesh> readDerivedMesh(xml_node node, const char* madeHow) {
    AVATARA_TRY(d, readMadeFrom(node, madeHow));
    AVATARA_TRY(definition, readRegionDefinition(xml_, node, d.from->mesh.vertexCount()));
    const Region region = selectRegion(definition, d.from->mesh.positions, d.from->mesh.normals);
    d.weights.assign(d.from->mesh.vertexCount(), 0.0f);
    for (std::size_t i = 0; i < region.vertices.size(); ++i) d.weights[region.vertices[i]] = region.weights[i];
    return d;
  }

  Result<MeshInstance> readGarment(xml_node node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"id", "mesh", "material", "offset"}));
    AVATARA_TRY(derived, readDerivedMesh(node, "a garment is made from"));
    AVATARA_TRY(offset, xml_.number(node, "offset", 0.004f));
    if (!(offset > 0.0f && offset <= 0.05f)) return xml_.error(node, "attribute 'offset' must be more than 0 and at most 0.05 (metres)");
    const MeshInstance& from = *derived.from;
    // The garment covers the region out to its half-weight line.
    geometry::Shell shell = geometry::offsetShell(from.mesh, derived.weights, offset);
    if (shell.mesh.triangles.empty()) return xml_.error(node, "covers no triangle of mesh '" + from.id + "'");
    shells_[derived.id] = {from.id, std::move(shell.source)};
    MeshInstance instance = derived.instance(std::move(shell.mesh));
    instance.mesh.name = derived.id;
    return instance;
  }

  // <hair id mesh material strands segments length width droop seed static damping bending>
  // with region shapes: strands grown from the region of `mesh` (geometry/hair.h), the part of
  // each strand nearer the root than `static` (a share of its length) carried rigidly, the rest
  // simulated (runtime/physics).
  Result<MeshInstance> readHair(xml_node node, DynamicMesh& dynamics) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"id", "mesh", "material", "strands", "segments", "length", "width", "droop", "seed",
                                              "static", "damping", "bending", "shape"}));
    AVATARA_TRY(derived, readDerivedMesh(node, "hair grows from"));
    const MeshInstance* mesh = derived.from;
    const std::string& id = derived.id;
    geometry::HairStyle style;
    AVATARA_TRY(strands, xml_.number(node, "strands", 1.0, 20000.0, float(style.strands)));
    AVATARA_TRY(segments, xml_.number(node, "segments", 1.0, 32.0, float(style.segments)));
    AVATARA_TRY(length, xml_.number(node, "length", 0.005, 1.5, style.length));
    AVATARA_TRY(width, xml_.number(node, "width", 0.0005, 0.05, style.width));
    AVATARA_TRY(droop, xml_.number(node, "droop", 0.0, 1.0, style.droop));
    AVATARA_TRY(seed, xml_.number(node, "seed", 0.0, 1e9, float(style.seed)));
    AVATARA_TRY(staticShare, xml_.number(node, "static", 0.0, 1.0, 0.2f));
    AVATARA_TRY(damping, xml_.number(node, "damping", 0.0, 0.5, dynamics.parameters.damping));
    AVATARA_TRY(bending, xml_.number(node, "bending", 0.0, 1.0, dynamics.parameters.bendingCompliance));
    AVATARA_TRY(shape, xml_.number(node, "shape", -1.0, 1.0, 1e-4f));
    style.strands = int(strands), style.segments = int(segments), style.length = length, style.width = width;
    style.droop = droop, style.seed = std::uint32_t(seed);
    geometry::Hair hair = geometry::growHair(mesh->mesh, derived.weights, style);
    if (hair.mesh.triangles.empty()) return xml_.error(node, "its region covers no triangle of mesh '" + mesh->id + "' to grow from");
    hair.mesh.name = id;
    // The strands' centre lines are simulated: a particle between each ribbon's two vertices,
    // springs along the strand and over every other point; at least the root is static,
    // whatever `static` says: a strand hangs from something.
    dynamics.mesh = id;
    const int points = style.segments + 1;
    for (std::size_t v = 0; v + 1 < hair.along.size(); v += 2) {
      const auto particle = std::uint32_t(dynamics.particles.size());
      dynamics.particles.push_back(0.5f * (hair.mesh.positions[v] + hair.mesh.positions[v + 1]));
      dynamics.particleOf.push_back(particle);
      dynamics.particleOf.push_back(particle);
      dynamics.isStatic.push_back(hair.along[v] <= staticShare + 1e-6f || hair.along[v] == 0.0f);
      const int index = int(particle) % points;
      const auto spring = [&](std::uint32_t back, physics::SpringKind kind) {
        dynamics.springs.push_back({particle - back, particle, glm::distance(dynamics.particles[particle - back], dynamics.particles[particle]), kind});
      };
      if (index >= 1) spring(1, physics::SpringKind::Structural);
      if (index >= 2) spring(2, physics::SpringKind::Bending);
    }
    dynamics.parameters.damping = damping;
    dynamics.parameters.bendingCompliance = bending;
    dynamics.parameters.shapeCompliance = shape;
    // Short hair held to its shape needs neither a fine substep nor many passes.
    dynamics.parameters.substep = 1.0f / 90.0f;
    dynamics.parameters.iterations = 2;
    settle(dynamics, hair.mesh);
    return derived.instance(std::move(hair.mesh));
  }

  // Gravity in the avatar's units; then the rest pose made the mesh as it hangs, not as it was
  // made: settled for a moment under gravity against its springs and its pull toward the made
  // shape, and baked into the mesh, so that the rest pose — and an export that carries it
  // rigidly — looks as the player shows it. The pull keeps aiming at the made shape (an offset
  // from the settled one), so the player's mesh hangs where it was settled rather than sagging
  // once more.
  void settle(DynamicMesh& dynamics, geometry::Mesh& mesh) const {
    dynamics.parameters.gravity = glm::vec3(0.0f, -9.81f, 0.0f) / std::max(avatar_.metresPerUnit, 1e-6f);
    if (dynamics.parameters.shapeCompliance < 0.0f) return;
    physics::MassSpring settling(dynamics.particles, dynamics.isStatic, dynamics.springs, dynamics.parameters);
    settling.step(1.5, {});
    dynamics.shapeOffsets.resize(dynamics.particles.size());
    for (std::size_t p = 0; p < dynamics.particles.size(); ++p) {
      dynamics.shapeOffsets[p] = dynamics.particles[p] - settling.positions()[p];
      dynamics.particles[p] = settling.positions()[p];
    }
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) mesh.positions[v] -= dynamics.shapeOffsets[dynamics.particleOf[v]];
    geometry::computeVertexNormals(mesh.positions, mesh.triangles, mesh.normals);
  }

  // <scarf id mesh material neck height offset around length width spread rows columns static
  // damping bending shape>: a scarf wound round the neck of `mesh` (geometry/scarf.h), skinned with
  // that mesh's weights like a garment; its band and the top `static` share of its ends carried,
  // the rest of the ends simulated (runtime/physics).
  Result<MeshInstance> readScarf(xml_node node, DynamicMesh& dynamics) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"id", "mesh", "material", "neck", "height", "offset", "around", "length", "width",
                                              "spread", "rows", "columns", "static", "damping", "bending", "shape"}));
    AVATARA_TRY(made, readMadeFrom(node, "a scarf is wound on"));
    const MeshInstance* from = made.from;
    const std::string& id = made.id;
    geometry::ScarfStyle style;
    AVATARA_TRY(neck, xml_.vec3(node, "neck"));
    AVATARA_TRY(height, xml_.number(node, "height", 0.005, 0.5, style.height));
    AVATARA_TRY(offset, xml_.number(node, "offset", 0.0, 0.1, style.offset));
    AVATARA_TRY(around, xml_.number(node, "around", 6.0, 256.0, float(style.around)));
    AVATARA_TRY(length, xml_.number(node, "length", 0.01, 2.0, style.length));
    AVATARA_TRY(width, xml_.number(node, "width", 0.005, 0.5, style.width));
    AVATARA_TRY(spread, xml_.number(node, "spread", -0.5, 0.5, style.spread));
    AVATARA_TRY(rows, xml_.number(node, "rows", 2.0, 128.0, float(style.rows)));
    AVATARA_TRY(columns, xml_.number(node, "columns", 2.0, 32.0, float(style.columns)));
    AVATARA_TRY(staticShare, xml_.number(node, "static", 0.0, 1.0, 0.1f));
    AVATARA_TRY(damping, xml_.number(node, "damping", 0.0, 0.5, 0.05f));
    AVATARA_TRY(bending, xml_.number(node, "bending", 0.0, 1.0, dynamics.parameters.bendingCompliance));
    AVATARA_TRY(shape, xml_.number(node, "shape", -1.0, 1.0, 1e-4f));
    style.neck = neck, style.height = height, style.offset = offset, style.around = int(around), style.length = length;
    style.width = width, style.spread = spread, style.rows = int(rows), style.columns = int(columns);
    auto wound = geometry::wrapScarf(from->mesh, style);
    if (!wound) return xml_.error(node, wound.error().message);
    geometry::Scarf& scarf = *wound;
    scarf.mesh.name = id;
    // Every vertex a particle; the band and the ends' tops static (the band always: a scarf
    // hangs from something), springs from the triangles.
    dynamics.mesh = id;
    dynamics.particles = scarf.mesh.positions;
    for (std::size_t v = 0; v < scarf.along.size(); ++v) {
      dynamics.particleOf.push_back(std::uint32_t(v));
      dynamics.isStatic.push_back(scarf.along[v] <= staticShare + 1e-6f);
    }
    std::vector<std::uint32_t> corners;
    for (const auto& t : scarf.mesh.triangles) corners.insert(corners.end(), t.begin(), t.end());
    dynamics.springs = physics::springsForMesh(dynamics.particles, corners);
    dynamics.parameters.damping = damping;
    dynamics.parameters.bendingCompliance = bending;
    dynamics.parameters.shapeCompliance = shape;
    dynamics.parameters.substep = 1.0f / 90.0f;
    dynamics.parameters.iterations = 4;
    dynamics.parameters.collideEveryPass = true;
    settle(dynamics, scarf.mesh);
    // Skinned like a garment: each vertex with the weights of the body vertex nearest it.
    shells_[id] = {from->id, std::move(scarf.source)};
    return made.instance(std::move(scarf.mesh));
  }

  // A mesh bound to no material of ours keeps the one its file gives it (the eyes' texture),
  // adopted once per file and renamed if our table already uses the name.
  std::string adoptFileMaterial(const io::ImportedScene& scene, const std::string& name) {
    const auto key = std::make_pair(scene.file.string(), name);
    if (auto it = adopted_.find(key); it != adopted_.end()) return it->second;
    for (const Material& m : scene.materials) {
      if (m.id != name) continue;
      Material copy = m;
      for (int n = 2; avatar_.findMaterial(copy.id); ++n) copy.id = name + "-" + std::to_string(n);
      adopted_[key] = copy.id;
      avatar_.materials.push_back(std::move(copy));
      return adopted_[key];
    }
    return {};
  }

  Result<Region> readRegion(xml_node node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"id", "mesh", "material"}));
    AVATARA_TRY(id, xml_.text(node, "id"));
    if (!regionIds_.insert(id).second) return xml_.error(node, "a region with id '" + id + "' already exists");
    AVATARA_TRY(meshId, xml_.text(node, "mesh"));
    const MeshInstance* mesh = avatar_.findMesh(meshId);
    if (!mesh) return xml_.error(node, "no mesh with id '" + meshId + "'");

    AVATARA_TRY(definition, readRegionDefinition(xml_, node, mesh->mesh.vertexCount()));
    Region region = selectRegion(definition, mesh->mesh.positions, mesh->mesh.normals);
    region.id = id;
    region.mesh = meshId;
    region.definition = std::move(definition);
    if (region.vertices.empty()) return xml_.error(node, "selects no vertex of mesh '" + meshId + "'");
    if (node.attribute("material")) {
      region.material = node.attribute("material").value();
      if (!avatar_.findMaterial(region.material))
        return xml_.error(node, "no material with id '" + region.material + "' in <materials>");
    }
    return region;
  }

  Result<Landmark> readLandmark(xml_node node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"name", "mesh", "position", "near"}));
    AVATARA_CHECK(xml_.allowChildren(node, {}));
    Landmark landmark;
    AVATARA_TRY(name, xml_.text(node, "name"));
    if (!landmarkNames_.insert(name).second) return xml_.error(node, "a landmark named '" + name + "' already exists");
    landmark.name = name;
    const bool hasPosition = bool(node.attribute("position"));
    const bool hasNear = bool(node.attribute("near"));
    if (hasPosition == hasNear) return xml_.error(node, "needs exactly one of 'position' or 'near'");
    if (hasPosition) {
      AVATARA_TRY(p, xml_.vec3(node, "position"));
      landmark.position = p;
      landmark.mesh = xml_.text(node, "mesh", "");
      if (!landmark.mesh.empty() && !avatar_.findMesh(landmark.mesh))
        return xml_.error(node, "no mesh with id '" + landmark.mesh + "'");
      return landmark;
    }
    // near="x y z": snap to the closest vertex of the mesh, so the landmark sits on the skin.
    AVATARA_TRY(meshId, xml_.text(node, "mesh"));
    const MeshInstance* mesh = avatar_.findMesh(meshId);
    if (!mesh) return xml_.error(node, "no mesh with id '" + meshId + "'");
    AVATARA_TRY(target, xml_.vec3(node, "near"));
    float best = std::numeric_limits<float>::max();
    const auto& positions = mesh->mesh.positions;
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const glm::vec3 d = positions[i] - target;
      const float d2 = glm::dot(d, d);
      if (d2 < best) {
        best = d2;
        landmark.vertex = static_cast<std::uint32_t>(i);
      }
    }
    if (!landmark.vertex) return xml_.error(node, "mesh '" + meshId + "' has no vertices");
    landmark.mesh = meshId;
    landmark.position = positions[*landmark.vertex];
    return landmark;
  }

  const XmlFile& xml_;
  const io::MeshImporter& importer_;
  const DataSearchPath& searchPath_;
  Avatar avatar_;
  std::map<std::string, io::ImportedScene> scenes_;
  std::map<std::pair<std::string, std::string>, std::string> adopted_;
  std::set<std::string> meshIds_, regionIds_, landmarkNames_;
  // Per garment, the mesh it was made from and, per garment vertex, that mesh's vertex.
  std::map<std::string, std::pair<std::string, std::vector<std::uint32_t>>> shells_;
};

}  // namespace

Result<Avatar> loadAvatar(const fs::path& description, const io::MeshImporter& importer,
                          const DataSearchPath& searchPath) {
  auto xml = XmlFile::load(description);
  if (!xml) return xml.error();
  return DescriptionReader(*xml, importer, searchPath).read();
}

}  // namespace avatara::model
