#include "apps/live-help/desk.h"

#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "apps/live-help/behaviour_clips.h"
#include "apps/live-help/clip_packet.h"
#include "motiondb/database.h"
#include "motiondb/database_unit_library.h"
#include "motiondb/schema.h"
#include "package/package.h"
#include "plugins/assimp/assimp_importer.h"
#include "plugins/espeak/espeak_engine.h"
#include "plugins/gltf/gltf_export.h"
#include "plugins/gltf/joint_tracks.h"
#include "plugins/gltf/morph_targets.h"
#include "plugins/gltf/performance_animation.h"
#include "plugins/opencc/opencc_scripts.h"
#include "runtime/core/data_path.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar.h"
#include "runtime/pipeline/pipeline.h"
#include "runtime/pipeline/scheduler.h"
#include "runtime/pipeline/streaming.h"
#include "runtime/player/performance_player.h"
#include "runtime/speech/tts_engine.h"

namespace avatara::livehelp {

struct Desk::State {
  double fps = 30.0;
  std::optional<model::Avatar> avatar;
  std::optional<face::FaceModel> face;
  dialogue::RecipeBook recipes;
  gltf::BakedTargets baked;
  gltf::HumanoidSkeleton skeleton;
  RestPose rest;
  std::string glb;
  std::vector<std::string> targetNames;
  std::map<std::string, std::string> clips;
  std::unique_ptr<plugins::EspeakEngine> engine;
  std::unique_ptr<pipeline::Pipeline> pipeline;
  std::optional<motiondb::Database> database;
  std::unique_ptr<motiondb::DatabaseUnitLibrary> units;

  // One schedule played, sampled and packed. `audio` may be null (a behaviour clip).
  Result<std::string> pack(const pipeline::Schedule& schedule, const speech::Speech* audio, const PacketInfo& info, std::uint32_t seed,
                           std::vector<std::string>& warnings) const {
    player::PerformanceOptions options;
    options.audioDuration = audio ? audio->duration() : schedule.duration;
    options.seed = seed;
    options.linearSkinning = true;  // as the browser skins
    player::PerformancePlayer performance(*avatar, &*face, schedule, options);
    // Always through the database when there is one: its rest units hold the arms down and
    // breathing between gestures, and in the clips that have none.
    if (units) {
      auto realised = performance.realiseGestures(*units);
      if (!realised) return realised.error();
      for (const std::string& f : (*realised)->skipped) warnings.push_back("the motion database has no unit for '" + f + "'");
    }
    const gltf::SampledPerformance sampled = gltf::samplePerformance(*avatar, performance, &*face, baked, fps);
    const gltf::JointTracks tracks = gltf::jointTracks(skeleton, *avatar->rig(), avatar->metresPerUnit, sampled);
    std::string wav;
    if (audio) {
      // The sound as the animation hears it: silent for the body's lead, then the voice.
      wav = speech::wavBytes(speech::withLeadingSilence(*audio, performance.lead()));
    }
    return clipPacket(info, sampled, tracks, rest, wav);
  }
};

Desk::Desk() : state_(std::make_unique<State>()) {}
Desk::~Desk() = default;

namespace {

Result<std::string> readWhole(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return errorAt(file.string(), "cannot be read back");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace

Result<std::unique_ptr<Desk>> Desk::open(const DeskOptions& options) {
  std::unique_ptr<Desk> desk(new Desk());
  State& s = *desk->state_;
  s.fps = options.framesPerSecond;
  const auto step = [&](const std::string& what, std::size_t done, std::size_t total) {
    if (options.progress) options.progress(what, done, total);
  };
  AVATARA_TRY(recipes, dialogue::loadRecipeBook(options.recipes));
  s.recipes = std::move(recipes);
  const plugins::AssimpImporter importer;
  AVATARA_TRY(avatar, package::loadAvatar(options.avatar, importer, DataSearchPath::fromEnvironment()));
  s.avatar = std::move(avatar);
  if (!s.avatar->rig()) return errorAt(options.avatar.string(), "has no rig; the page animates the exported skeleton");
  AVATARA_TRY(face, face::loadFaceModel(*s.avatar));
  s.face = std::move(face);
  s.baked = gltf::bakeTargets(*s.avatar, *s.face, [&](std::size_t done, std::size_t total) { step("morph targets", done, total); });
  for (const gltf::TargetRecipe& r : s.baked.recipes) s.targetNames.push_back(r.name);

  // The page's avatar: exported once, kept in memory.
  const auto file = std::filesystem::temp_directory_path() / ("avatara-live-help-" + std::to_string(::getpid()) + ".glb");
  gltf::GltfOptions glb;
  glb.targets = &s.baked;
  auto written = gltf::writeGlb(*s.avatar, &*s.face, file, glb);
  if (!written) return written.error();
  auto bytes = readWhole(file);
  std::error_code ignored;
  std::filesystem::remove(file, ignored);
  if (!bytes) return bytes.error();
  s.glb = std::move(bytes).value();
  s.skeleton = gltf::exportedSkeleton(*s.avatar);
  s.rest = restPose(s.skeleton, s.avatar->metresPerUnit);

  // One voice and one pipeline for every visitor: jobs queue through its stages' threads.
  AVATARA_TRY(engine, plugins::EspeakEngine::create());
  s.engine = std::move(engine);
  pipeline::StageContext context = pipeline::stageContextFor(*s.avatar, s.engine.get(), s.fps, false);
  if (auto scripts = plugins::OpenccScripts::create()) context.chineseScripts = *scripts;
  context.gestureFunctions = motiondb::seededFunctionNames();
  AVATARA_TRY(made, pipeline::Pipeline::standard(pipeline::StageRegistry::withBuiltins(), context));
  s.pipeline = std::move(made);

  std::optional<std::filesystem::path> db = options.motionDatabase;
  if (!db) db = package::packagedMotionDatabase(s.avatar->description.parent_path());
  if (db) {
    AVATARA_TRY(database, motiondb::Database::open(*db));
    s.database.emplace(std::move(database));
    AVATARA_TRY(units, motiondb::DatabaseUnitLibrary::load(*s.database));
    s.units = std::move(units);
  }

  std::size_t done = 0;
  const auto schedules = behaviourSchedules();
  for (const auto& [name, schedule] : schedules) {
    std::vector<std::string> warnings;
    PacketInfo info;
    info.type = "clip";
    info.behaviour = name;
    AVATARA_TRY(packet, s.pack(schedule, nullptr, info, 7, warnings));
    s.clips[name] = std::move(packet);
    step("behaviour clips", ++done, schedules.size());
  }
  return desk;
}

const dialogue::RecipeBook& Desk::recipes() const { return state_->recipes; }
const std::string& Desk::glb() const { return state_->glb; }
const std::vector<std::string>& Desk::targetNames() const { return state_->targetNames; }
const std::map<std::string, std::string>& Desk::behaviourClips() const { return state_->clips; }

std::string Desk::name(const std::string& language) const {
  const dialogue::RecipeSet* set = state_->recipes.language(language);
  return set ? set->name : std::string();
}

Result<Performed> Desk::perform(const dialogue::Turn& turn, std::uint32_t answer,
                                const std::function<bool(std::string packet, const std::string& text)>& deliver) const {
  const State& s = *state_;
  Performed performed;
  const auto started = std::chrono::steady_clock::now();
  std::uint32_t index = 0;
  auto streamed = pipeline::streamScript(
      *s.pipeline, turn.script, "answer " + std::to_string(answer) + " (" + turn.intent + ")",
      [&](const pipeline::Job& job, const pipeline::Schedule& schedule, double) -> Status {
        std::string text;
        for (const pipeline::ScheduledWord& w : schedule.words) text += (text.empty() || turn.language == "zh" ? "" : " ") + w.text;
        PacketInfo info;
        info.answer = answer;
        info.index = index;
        info.text = text;
        AVATARA_TRY(packet, s.pack(schedule, job.audio.get(), info, answer * 131u + index, performed.warnings));
        if (index == 0)
          performed.firstPacketSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        ++index;
        performed.duration += schedule.duration;
        if (!deliver(std::move(packet), text)) {
          performed.stopped = true;
          return Error{"stopped"};
        }
        return success();
      });
  performed.sentences = index;
  if (!streamed && !performed.stopped) return streamed.error();
  if (streamed) performed.warnings.insert(performed.warnings.end(), streamed->warnings.begin(), streamed->warnings.end());
  return performed;
}

}  // namespace avatara::livehelp
