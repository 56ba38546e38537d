// avatara export: an avatar into a file other programs read — glTF 2.0 binary (.glb) with the
// Mixamo-named skeleton, skinned meshes and the muscle face baked into morph targets, and a
// spoken sentence as its animation with the speech and the timings beside it.
#include <algorithm>
#include <chrono>
#include <iostream>

#include "apps/avatara/command_line.h"
#include "apps/avatara/package_report.h"
#include "apps/avatara/performance.h"
#include "apps/avatara/recorded_speech.h"
#include "package/package.h"
#include "plugins/assimp/assimp_importer.h"
#include "plugins/espeak/espeak_engine.h"
#include "plugins/gltf/gltf_export.h"
#include "plugins/gltf/morph_targets.h"
#include "plugins/gltf/performance_animation.h"
#include "plugins/gltf/talking_head.h"
#include "runtime/core/atomic_file.h"
#include "runtime/player/performance_player.h"
#include "runtime/speech/tts_engine.h"
#include "runtime/core/json_writer.h"
#include "runtime/face/face_model.h"
#include "runtime/io/registry.h"
#include "runtime/model/avatar.h"

namespace avatara::cli {

namespace {

std::vector<FlagSpec> exportFlags() {
  std::vector<FlagSpec> flags = {
      {"avatar", "FILE", "avatar description (XML) with a <skeleton>"},
      {"format", "avatara|glb|vrm", "what to write (default: from the --out file's extension)"},
      {"out", "FILE", "where to write it"},
      {"author", "NAME", "a VRM's author, in its meta (default: Avatara)"},
      {"licence", "URL", "a VRM's licence (default: https://vrm.dev/licenses/1.0/)"},
  };
  // A sentence to add as the file's animation: the flags of `say`.
  for (const FlagSpec& f : kPerformanceFlags)
    if (f.name != "avatar") flags.push_back(f);
  // How it is played; --motion-db is packed into an .avatara too.
  flags.insert(flags.end(), kPlayingFlags.begin(), kPlayingFlags.end());
  flags.push_back({"json", "", "print what was written, every morph target and how it was made, and the linear-blend error"});
  return flags;
}

const CommandHelp kHelp = {
    "avatara export --avatar FILE --out FILE.avatara|FILE.glb|FILE.vrm [--format avatara|glb|vrm] [--json]\n"
    "                      [--text \"...\" [--lang en|zh] | --script FILE.xml] [--motion-db FILE.db] [--fps 30]",
    "As .avatara: one SQLite file holding the description and every file it names (meshes in\n"
    "Avatara's own form, the face, speech and skeleton files, --motion-db's database), which\n"
    "every command and the editor open in place of avatar.xml (docs/package.md).\n"
    "As .glb, glTF 2.0 binary: a root node Armature with the skeleton (Mixamo joint\n"
    "names, +Y along each bone) and the skinned meshes; the skin's head carries the muscle face\n"
    "as morph targets — the 15 Oculus visemes (viseme_PP …), ARKit's 52 blend shapes (jawOpen,\n"
    "mouthSmileLeft …), the 20 visemes (avatara_viseme_01 …), every expression\n"
    "(avatara_expression_joy …) and each muscle and rotator alone (avatara_channel_…).\n"
    "With --text or --script the sentence is spoken (espeak-ng) and played, and added as the\n"
    "file's animation — morph weights, head, gaze, gestures — with FILE.wav (the speech, from the\n"
    "animation's start) and FILE.json (words and Oculus visemes, TalkingHead's speakAudio form)\n"
    "beside it. As .vrm (VRM 1.0) the skin is bound in a T-pose, grounded, with VRMC_vrm's humanoid\n"
    "bones, meta (--author, --licence) and expressions (aa ih ou ee oh, blinks, happy angry sad\n"
    "relaxed surprised, every other expression as a custom one). docs/export.md lists every target."};

struct SpokenSentence {
  std::optional<player::PerformancePlayer> performance;
  speech::Speech speech;
  double fps = 30.0;
};

// The sentence of --text or --script, scheduled and played as `say` plays it.
std::optional<int> speakSentence(const Flags& flags, const model::Avatar& avatar, const face::FaceModel* face, SpokenSentence& out) {
  auto request = performanceRequest(flags);
  if (!request) return usageError("export", request.error().message);
  if (auto checked = playingOptions(flags, 0.0); !checked) return usageError("export", checked.error().message);
  auto engine = plugins::EspeakEngine::create();
  if (!engine) return fail("export", engine.error().message);
  request->recordings = recordingReader(avatar);
  auto scheduler = pipeline::Scheduler::create(avatar, **engine, *request);
  if (!scheduler) return fail("export", scheduler.error().message);
  if (auto submitted = (*scheduler)->submit(); !submitted) return fail("export", submitted.error().message);
  auto job = (*scheduler)->wait();
  if (!job) return fail("export", job.error().message);
  printWarnings("export", job->warnings);
  out.performance.emplace(avatar, face, *job->schedule, *playingOptions(flags, job->audio->duration()));
  if (auto exit = spliceGestures("export", flags, avatar, *out.performance)) return *exit;
  out.speech = speech::withLeadingSilence(*job->audio, out.performance->lead());
  out.fps = request->framesPerSecond;
  return std::nullopt;
}

// The avatar and everything it names, as one .avatara package (package/package.h).
int exportPackage(const Flags& flags, const std::string& out) {
  for (const char* name : {"text", "script", "lang", "config", "mode", "fps", "still", "no-blinks", "seed", "blink-seed", "author", "licence"})
    if (flags.has(name)) return usageError("export", std::string("--") + name + " is not for a package");
  // Loaded first: a description that does not load is not packed.
  std::optional<model::Avatar> avatar;
  if (auto exit = loadAvatarFlag("export", flags, avatar)) return *exit;
  const plugins::AssimpImporter importer;
  package::PackOptions options;
  if (auto db = flags.get("motion-db")) options.motionDatabase = *db;
  options.progress = [](std::size_t done, std::size_t total) { reportProgress("packing", done, total); };
  const auto started = std::chrono::steady_clock::now();
  auto written = package::writePackage(avatar->description, out, importer, DataSearchPath::fromEnvironment(), options);
  if (!written) return fail("export", written.error().message);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (!flags.has("json")) {
    std::cout << out << "\n";
    return kExitOk;
  }
  std::cout << packageJson(*written, seconds) << "\n";
  return kExitOk;
}

}  // namespace

int runExport(const std::vector<std::string>& args) {
  const auto kFlags = exportFlags();
  Flags flags;
  if (auto exit = parseCommand("export", args, kFlags, kHelp, flags)) return *exit;
  const auto out = flags.get("out");
  if (!out || out->empty()) return usageError("export", "--out FILE is required");
  const std::string extension = io::lowerExtension(*out);
  std::string format = flags.get("format").value_or(extension.empty() ? "" : extension.substr(1));
  if (format != "glb" && format != "vrm" && format != "avatara")
    return usageError("export", flags.has("format") ? "--format must be avatara, glb or vrm, got '" + format + "'"
                                                     : "cannot tell the format from '" + *out + "'; name it .avatara, .glb or .vrm, or give --format");
  if (extension != "." + format) return usageError("export", "a " + format + " export is written to a ." + format + " file, not '" + *out + "'");
  const bool vrm = format == "vrm";
  const bool spoken = flags.has("text") || flags.has("script");
  if (vrm && spoken) return usageError("export", "a VRM holds no animation; export a sentence as .glb");
  for (const char* name : {"author", "licence"})
    if (flags.has(name) && !vrm) return usageError("export", std::string("--") + name + " is for a VRM's meta: give --format vrm");
  if (format == "avatara") return exportPackage(flags, *out);
  for (const char* name : {"motion-db", "lang", "config", "mode", "fps", "still", "no-blinks", "seed", "blink-seed"})
    if (flags.has(name) && !spoken) return usageError("export", std::string("--") + name + " is for a sentence: give --text or --script");

  std::optional<model::Avatar> avatar;
  if (auto exit = loadAvatarFlag("export", flags, avatar)) return *exit;
  std::optional<face::FaceModel> face;
  const bool hasFace = std::any_of(avatar->parts.begin(), avatar->parts.end(), [](const model::Part& p) { return !p.motion.face.empty(); });
  if (hasFace) {
    auto loaded = face::loadFaceModel(*avatar);
    if (!loaded) return fail("export", loaded.error().message);
    face = std::move(*loaded);
  }
  if (!avatar->rig()) return fail("export", avatar->description.string() + ": the avatar has no <skeleton>; a glTF export needs its rig (avatara rig)");
  SpokenSentence sentence;
  if (spoken)
    if (auto exit = speakSentence(flags, *avatar, face ? &*face : nullptr, sentence)) return *exit;

  const auto started = std::chrono::steady_clock::now();
  // Baked here, once, for the file, its animation and the report of --json.
  gltf::BakedTargets baked;
  if (face)
    baked = gltf::bakeTargets(*avatar, *face, [](std::size_t done, std::size_t total) { reportProgress("baking morph targets", done, total); });
  gltf::GltfOptions options;
  options.targets = &baked;
  std::optional<gltf::SampledPerformance> sampled;
  const std::filesystem::path glb(*out);
  const std::filesystem::path wav = std::filesystem::path(glb).replace_extension(".wav");
  const std::filesystem::path timings = std::filesystem::path(glb).replace_extension(".json");
  if (spoken) {
    sampled = gltf::samplePerformance(*avatar, *sentence.performance, face ? &*face : nullptr, baked, sentence.fps,
                                      [](std::size_t done, std::size_t total) { reportProgress("sampling frame", done, total); });
    sampled->audio = wav.filename().string();
    options.animation = &*sampled;
    // The sound and the timings first: a file whose animation names a WAV never lacks it.
    if (auto written = speech::writeWav(sentence.speech, wav.string()); !written) return fail("export", written.error().message);
    if (auto written = writeFileAtomically(timings, gltf::talkingHeadJson(*sampled)); !written) return fail("export", written.error().message);
  }
  gltf::VrmMeta meta;
  if (auto author = flags.get("author")) meta.authors = {*author};
  if (auto licence = flags.get("licence")) meta.licenseUrl = *licence;
  if (vrm) options.vrm = &meta;
  auto written = gltf::writeGlb(*avatar, face ? &*face : nullptr, glb, options);
  if (!written) return fail("export", written.error().message);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  if (!flags.has("json")) {
    std::cout << *out << "\n";
    if (spoken) std::cout << wav.string() << "\n" << timings.string() << "\n";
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
    for (const gltf::TargetRecipe& r : baked.recipes)
      json.beginObject().key("name").value(r.name).key("set").value(gltf::toString(r.set)).key("madeFrom").value(r.madeFrom)
          .key("zero").value(r.zero()).endObject();
    json.endArray().key("linearBlendError").beginArray();
    for (const gltf::BlendError& e : gltf::measureBlendError(*avatar, *face, baked))
      json.beginObject().key("what").value(e.what).key("maxMillimetres").value(e.maxMillimetres).endObject();
  }
  json.endArray();
  if (sampled) {
    json.key("animation").beginObject().key("frames").value(written->animationFrames).key("fps").value(sampled->fps);
    json.key("duration").value(double(sampled->times.back())).key("speechStart").value(sampled->lead);
    json.key("animatedJoints").value(written->animatedJoints).key("audio").value(wav.string()).key("timings").value(timings.string());
    json.key("words").value(sampled->words.size()).key("visemes").value(sampled->visemes.size());
    if (face) {
      // How far the file's blended targets stray from the muscle face, frame by frame.
      std::vector<double> errors = gltf::faceErrorPerFrame(*avatar, *face, baked, *sampled);
      std::sort(errors.begin(), errors.end());
      json.key("faceErrorMillimetres").beginObject().key("median").value(errors[errors.size() / 2]).key("max").value(errors.back()).endObject();
    }
    json.endObject();
  }
  json.endObject();
  std::cout << json.text() << "\n";
  return kExitOk;
}

}  // namespace avatara::cli
