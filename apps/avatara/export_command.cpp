// avatara export: an avatar into a file other programs read — glTF 2.0 binary (.glb) with the
// Mixamo-named skeleton, skinned meshes and the muscle face baked into morph targets.
#include <algorithm>
#include <chrono>
#include <iostream>

#include "apps/avatara/command_line.h"
#include "plugins/gltf/gltf_export.h"
#include "plugins/gltf/morph_targets.h"
#include "runtime/core/json_writer.h"
#include "runtime/face/face_model.h"
#include "runtime/io/registry.h"
#include "runtime/model/avatar.h"

namespace avatara::cli {

namespace {

const std::vector<FlagSpec> kFlags = {
    {"avatar", "FILE", "avatar description (XML) with a <skeleton>"},
    {"format", "glb", "what to write (default: from the --out file's extension)"},
    {"out", "FILE", "where to write it"},
    {"json", "", "print what was written, every morph target and how it was made, and the linear-blend error"},
};

const CommandHelp kHelp = {
    "avatara export --avatar FILE --out FILE.glb [--format glb] [--json]",
    "Writes the avatar as glTF 2.0 binary: a root node Armature with the skeleton (Mixamo joint\n"
    "names, +Y along each bone) and the skinned meshes; the skin's head carries the muscle face\n"
    "as morph targets — the 15 Oculus visemes (viseme_PP …), ARKit's 52 blend shapes (jawOpen,\n"
    "mouthSmileLeft …), the 20 visemes (avatara_viseme_01 …) and every expression\n"
    "(avatara_expression_joy …). docs/export.md lists how each target is made."};

}  // namespace

int runExport(const std::vector<std::string>& args) {
  Flags flags;
  if (auto exit = parseCommand("export", args, kFlags, kHelp, flags)) return *exit;
  const auto out = flags.get("out");
  if (!out || out->empty()) return usageError("export", "--out FILE is required");
  const std::string extension = io::lowerExtension(*out);
  std::string format = flags.get("format").value_or(extension.empty() ? "" : extension.substr(1));
  if (format != "glb")
    return usageError("export", flags.has("format") ? "--format must be glb, got '" + format + "'"
                                                     : "cannot tell the format from '" + *out + "'; name it .glb or give --format glb");
  if (extension != ".glb") return usageError("export", "a glb export is written to a .glb file, not '" + *out + "'");

  std::optional<model::Avatar> avatar;
  if (auto exit = loadAvatarFlag("export", flags, avatar)) return *exit;
  std::optional<face::FaceModel> face;
  const bool hasFace = std::any_of(avatar->parts.begin(), avatar->parts.end(), [](const model::Part& p) { return !p.motion.face.empty(); });
  if (hasFace) {
    auto loaded = face::loadFaceModel(*avatar);
    if (!loaded) return fail("export", loaded.error().message);
    face = std::move(*loaded);
  }
  const auto started = std::chrono::steady_clock::now();
  // Baked here, once, for the file and for the report of --json.
  std::optional<gltf::BakedTargets> baked;
  if (face)
    baked = gltf::bakeTargets(*avatar, *face, [](std::size_t done, std::size_t total) { reportProgress("baking morph targets", done, total); });
  gltf::GltfOptions options;
  options.targets = baked ? &*baked : nullptr;
  auto written = gltf::writeGlb(*avatar, face ? &*face : nullptr, *out, options);
  if (!written) return fail("export", written.error().message);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  if (!flags.has("json")) {
    std::cout << *out << "\n";
    return kExitOk;
  }
  JsonWriter json;
  json.beginObject().key("file").value(*out).key("format").value(format).key("bytes").value(written->bytes);
  json.key("seconds").value(seconds).key("meshes").value(written->meshes).key("vertices").value(written->vertices);
  json.key("triangles").value(written->triangles);
  json.key("joints").beginArray();
  for (const std::string& name : written->jointNames) json.value(name);
  json.endArray().key("morphingMeshes").beginArray();
  for (const std::string& name : written->morphingMeshes) json.value(name);
  json.endArray().key("targets").beginArray();
  if (face) {
    for (const gltf::TargetRecipe& r : baked->recipes)
      json.beginObject().key("name").value(r.name).key("set").value(gltf::toString(r.set)).key("madeFrom").value(r.madeFrom)
          .key("zero").value(r.zero()).endObject();
    json.endArray().key("linearBlendError").beginArray();
    for (const gltf::BlendError& e : gltf::measureBlendError(*avatar, *face, *baked))
      json.beginObject().key("what").value(e.what).key("maxMillimetres").value(e.maxMillimetres).endObject();
  }
  json.endArray().endObject();
  std::cout << json.text() << "\n";
  return kExitOk;
}

}  // namespace avatara::cli
