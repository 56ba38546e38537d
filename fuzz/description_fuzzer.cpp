// The avatar's own files beside the face: the avatar description (meshes come from a small
// stand-in importer, so each run takes milliseconds, not the seconds of the human mesh), the
// biped template, an authored gesture clip, a phoneme map, behaviour rules and a pipeline
// configuration. The first byte picks the kind.
#include "fuzz/fuzz_support.h"
#include "runtime/body/biped.h"
#include "runtime/body/keyframe_clip.h"
#include "runtime/core/data_path.h"
#include "runtime/core/xml_file.h"
#include "runtime/io/mesh_importer.h"
#include "runtime/model/avatar_description.h"
#include "runtime/pipeline/pipeline.h"
#include "runtime/pipeline/stages.h"
#include "runtime/speech/phoneme_map.h"

using namespace avatara;

namespace {

// A flat sheet of n × n vertices.
void grid(geometry::Mesh& mesh, glm::vec3 corner, glm::vec2 extent, int n) {
  const auto base = std::uint32_t(mesh.positions.size());
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      mesh.positions.push_back(corner + glm::vec3(extent.x * float(x) / float(n - 1), extent.y * float(y) / float(n - 1), 0.0f));
  for (int y = 0; y + 1 < n; ++y)
    for (int x = 0; x + 1 < n; ++x) {
      const auto i = base + std::uint32_t(y * n + x), row = std::uint32_t(n);
      mesh.triangles.push_back({i, i + 1, i + row});
      mesh.triangles.push_back({i + 1, i + row + 1, i + row});
    }
}

// Every file holds the sample's objects, each the same sheets where the body and the face are,
// fine enough around the mouth and eyes that the sample's regions and landmarks find vertices.
class StandInImporter final : public io::MeshImporter {
 public:
  Result<io::ImportedScene> read(const std::filesystem::path& file) const override {
    io::ImportedScene scene;
    scene.file = file;
    for (const char* name : {"human-base", "human-highpolyeyes", "teeth_upper", "teeth_lower", "tongue"}) {
      if (file.stem() == "tongue" && std::string_view(name) != "tongue") continue;  // a file of one object
      io::ImportedMesh m;
      m.mesh.name = name;
      // The body as a coarse sheet, the face as two fine ones (4 mm apart, at the depths of
      // the lips and of the mouth's inside).
      grid(m.mesh, {-0.3f, 0.0f, 0.10f}, {0.6f, 1.7f}, 12);
      grid(m.mesh, {-0.1f, 1.40f, 0.140f}, {0.2f, 0.30f}, 60);
      grid(m.mesh, {-0.1f, 1.40f, 0.146f}, {0.2f, 0.30f}, 60);
      geometry::computeVertexNormals(m.mesh.positions, m.mesh.triangles, m.mesh.normals);
      m.material = "stand-in";
      m.mesh.sourceFaceCount = m.mesh.triangles.size();
      scene.meshes.push_back(std::move(m));
    }
    model::Material material;
    material.id = "stand-in";
    scene.materials.push_back(material);
    return scene;
  }
};

}  // namespace

extern "C" int AVATARA_FUZZ_ENTRY(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string_view text = fuzz::bytesOf(data + 1, size - 1);
  const std::filesystem::path samples = fuzz::sourcePath("samples");
  switch (data[0] % 6) {
    case 0: {
      // The sample's folder is on the search path, so the description's relative names resolve.
      const DataSearchPath search({samples / "avatars/makehuman", "/usr/share/assimp/models", "/usr/share/rime-data"});
      fuzz::note(model::loadAvatar(fuzz::writeInput(text, "avatar.xml"), StandInImporter(), search));
      break;
    }
    case 1:
      fuzz::note(body::loadBipedTemplate(fuzz::writeInput(text, "biped.xml")));
      break;
    case 2: {
      // The sample's biped at the markers its description keeps; the clip beside the sample's
      // poses, which clips name by relative paths.
      static const body::Skeleton skeleton = [&] {
        auto xml = XmlFile::load(samples / "avatars/makehuman/avatar.xml");
        body::Markers markers;
        for (pugi::xml_node m : xml->root().select_node("//skeleton").node().children("marker"))
          markers[m.attribute("name").value()] = *xml->vec3(m, "position");
        std::error_code ec;
        std::filesystem::create_directories(fuzz::scratch() / "motions", ec);
        std::filesystem::create_directory_symlink(samples / "motions/poses", fuzz::scratch() / "motions/poses", ec);
        return *body::fitSkeleton(*body::loadBipedTemplate(samples / "skeletons/biped.xml"), markers);
      }();
      fuzz::note(body::loadKeyframedClip(fuzz::writeInput(text, "motions/clip.xml"), skeleton));
      break;
    }
    case 3:
      fuzz::note(speech::loadPhonemeMap(fuzz::writeInput(text, "phonemes.xml")));
      break;
    case 4: {
      pipeline::StageContext context;
      context.behaviourRules["en"] = fuzz::writeInput(text, "rules.xml");
      fuzz::note(pipeline::makeRecommendStage(context, {}));
      break;
    }
    case 5: {
      pipeline::StageContext context;  // no TTS: the stages are made, not run
      fuzz::note(pipeline::Pipeline::fromConfig(fuzz::writeInput(text, "pipeline.xml"), pipeline::StageRegistry::withBuiltins(), context));
      break;
    }
  }
  return 0;
}
