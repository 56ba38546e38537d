// avatara rig: fit the biped to the avatar's body and keep the markers in its description.
#include <iostream>

#include "apps/avatara/command_line.h"
#include "runtime/body/biped.h"
#include "runtime/body/marker_fit.h"
#include "runtime/body/rig.h"
#include "runtime/core/json_writer.h"
#include "runtime/core/data_path.h"
#include "runtime/model/description_copy.h"
#include "runtime/model/marker_writer.h"

namespace avatara::cli {

namespace {

const std::vector<FlagSpec> kRigFlags = {
    {"avatar", "FILE", "avatar description with a <skeleton>"},
    {"refit", "", "estimate the markers from the mesh again, replacing the ones written"},
    {"out", "FILE.xml", "write a copy of the description with the markers there (default: the description itself)"},
    {"json", "", "print the result as JSON"},
};

const CommandHelp kHelp = {
    "avatara rig --avatar FILE [--refit] [--out FILE.xml] [--json]",
    "Fits the biped template to the avatar's body: estimates the markers (ankles, knees, hips,\n"
    "pelvis, chest, neck, head, shoulders, elbows, wrists, toes) from the mesh where the\n"
    "description has none, places each finger joint on the mesh's finger (a marker named after\n"
    "the joint), computes Physique envelope weights, and writes the markers into the\n"
    "description's <skeleton> so an animator can move them."};

}  // namespace

int runRig(const std::vector<std::string>& args) {
  Flags flags;
  if (auto exit = parseCommand("rig", args, kRigFlags, kHelp, flags)) return *exit;
  std::optional<model::Avatar> avatar;
  if (auto exit = loadAvatarFlag("rig", flags, avatar)) return *exit;
  // The description loaded: for a package, its mounted avatar.xml, which is read-only.
  const std::string file = avatar->description.string();
  const body::Rig* rig = avatar->rig();
  if (!rig) return fail("rig", file + ": no part has a <skeleton>");
  body::Markers markers = rig->markers;
  if (flags.has("refit")) {
    const geometry::Mesh& mesh = avatar->findMesh(rig->mesh)->mesh;
    auto fitted = body::fitMarkers(mesh);
    if (!fitted) return fail("rig", fitted.error().message);
    markers = *fitted;
    // The finger joints onto the mesh's fingers again, from the new wrists and fingertips.
    for (const model::Part& part : avatar->parts) {
      if (!part.motion.rig) continue;
      auto biped = body::loadBipedTemplate(part.motion.bipedTemplate);
      if (!biped) return fail("rig", biped.error().message);
      if (auto added = body::addFingerMarkers(*biped, mesh, markers); !added) return fail("rig", added.error().message);
    }
  }
  // With --out the description is copied first (its own files with it, references to shared
  // ones kept), so a tracked sample stays as it is.
  std::string target = file;
  if (auto out = flags.get("out")) {
    auto copied = model::copyDescription(file, *out, DataSearchPath::fromEnvironment());
    if (!copied) return fail("rig", copied.error().message);
    target = *out;
  }
  if (auto written = model::writeSkeletonMarkers(target, markers); !written) return fail("rig", written.error().message);
  std::size_t counts[body::kMaxInfluences];
  for (std::size_t k = 0; k < body::kMaxInfluences; ++k) counts[k] = rig->weights.batches[k].vertices.size();
  if (flags.has("json")) {
    JsonWriter json;
    json.beginObject().key("avatar").value(target).key("joints").value(rig->skeleton.size()).key("markers").value(markers.size());
    json.key("envelopes").value(rig->envelopes.size()).key("verticesByInfluenceCount").beginArray();
    for (std::size_t count : counts) json.value(count);
    std::cout << json.endArray().endObject().text();
  } else {
    std::cout << "rigged " << rig->mesh << ": " << rig->skeleton.size() << " joints, " << rig->envelopes.size()
              << " envelopes; vertices with 1/2/3/4 influences: " << counts[0] << "/" << counts[1] << "/" << counts[2]
              << "/" << counts[3] << "\nmarkers written to " << target << "\n";
  }
  return kExitOk;
}

}  // namespace avatara::cli
