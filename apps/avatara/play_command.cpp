// avatara play: a motion-capture clip retargeted onto the avatar and rendered to video or frames.
#include <cmath>
#include <filesystem>
#include <iostream>

#include "apps/avatara/antialias_flag.h"
#include "apps/avatara/command_line.h"
#include "apps/avatara/level_flag.h"
#include "apps/avatara/mapping_flags.h"
#include "plugins/assimp/assimp_clip_importer.h"
#include "plugins/ffmpeg/ffmpeg_video.h"
#include "render/frame_recorder.h"
#include "render/frame_sink.h"
#include "render/offscreen_renderer.h"
#include "runtime/body/keyframe_clip.h"
#include "runtime/body/rig.h"
#include "runtime/model/avatar.h"
#include "runtime/core/json_writer.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/core/atomic_file.h"
#include "runtime/player/clip_player.h"
#include "runtime/player/performance_metrics.h"

namespace avatara::cli {

namespace {

const std::vector<FlagSpec> kPlayFlags = {
    {"avatar", "FILE", "avatar description with a <skeleton>"},
    {"clip", "FILE", "the motion to play: BVH, anything assimp reads (FBX, glTF, ...), or a gesture clip (.xml, docs/motion-database.md)"},
    {"from", "S", "start time in the clip, seconds (default 0)"},
    {"to", "S", "end time in the clip, seconds (default: its end)"},
    {"fps", "N", "frames per second of the output (default 30)"},
    {"size", "WxH", "frame size (default 540x720)"},
    antialiasFlag("post-process"),
    levelFlag(),
    {"angle", "DEG", "camera turned this far about the vertical, toward the avatar's left (default 0: front)"},
    {"out", "FILE.mp4|DIR", "an H.264 video, or a folder for PNG frames"},
    {"metrics", "FILE.json", "also write per-frame measures: lip and lid gaps, eyeball offsets (docs/performance-metrics.md)"},
    kUpFlag,
    kUnitFlag,
    {"json", "", "print what was played as JSON"},
};

const CommandHelp kHelp = {
    "avatara play --avatar FILE --clip FILE.bvh|.fbx|.gltf|.xml|... [--from S] [--to S] [--fps 30] --out FILE.mp4|DIR\n"
    "                    [--metrics FILE.json] [--lod N|auto]",
    "Retargets the clip onto the avatar's biped (joint maps chosen by the clip's joint names, or\n"
    "its limbs read from the hierarchy; up axis and unit read from its pose; docs/skeleton.md),\n"
    "skins the body and renders every frame offscreen (xvfb-run -a without a display); an .mp4\n"
    "is streamed into ffmpeg, anything else is a folder of PNG frames. A gesture clip (<gesture-clip>\n"
    "keyed on the biped) plays as it is, over its base pose."};

// A gesture clip is keyed on the avatar's own skeleton; anything else is a capture to retarget.
Result<player::ClipPlayer> openPlayer(const model::Avatar& avatar, const std::filesystem::path& path, const std::string& name,
                                      const body::MappingOverrides& overrides) {
  if (path.extension() == ".xml") {
    if (!avatar.rig()) return errorAt(avatar.description.string(), "no part has a <skeleton> to play motion on");
    AVATARA_TRY(gesture, body::loadKeyframedClip(path, avatar.rig()->skeleton));
    return player::ClipPlayer::onRig(avatar, std::move(gesture.clip));
  }
  AVATARA_TRY(source, plugins::clipImporters().read(path));
  return player::ClipPlayer::create(avatar, source, name, overrides);
}

}  // namespace

int runPlay(const std::vector<std::string>& args) {
  Flags flags;
  if (auto exit = parseCommand("play", args, kPlayFlags, kHelp, flags)) return *exit;
  const auto file = flags.get("avatar"), clipFile = flags.get("clip"), out = flags.get("out");
  if (!file || !clipFile || !out) return usageError("play", "--avatar, --clip and --out are required");
  if (std::filesystem::path(*out).has_extension() && !plugins::isVideoFile(*out))
    return usageError("play", "--out must be a folder or a video file ending in " + std::string(plugins::kVideoExtensions) + ", got '" + *out + "'");
  double from = 0.0, to = -1.0, fps = 30.0, angle = 0.0;
  if (!numberFlag(flags, "angle", -360, 360, angle)) return usageError("play", "--angle must be degrees");
  if (!numberFlag(flags, "from", 0, 1e6, from)) return usageError("play", "--from must be seconds");
  if (!numberFlag(flags, "to", 0, 1e6, to)) return usageError("play", "--to must be seconds");
  if (!numberFlag(flags, "fps", 1, 240, fps)) return usageError("play", "--fps must be 1..240");
  const auto size = parseSize(flags.get("size").value_or("540x720"));
  if (!size) return usageError("play", "--size must be WxH");
  const auto draw = drawOptionsFrom(flags, "play", "post-process");
  if (!draw) return kExitUsage;

  auto avatar = loadAvatarFile(*file);
  if (!avatar) return fail("play", avatar.error().message);
  // The level is chosen before the clip is read: as the avatar stands, framed whole (the
  // performance's camera frames at least that much, so it draws the avatar no larger).
  const float aspect = float(size->first) / float(size->second);
  const render::Camera standing = render::frameBox(avatar->bounds(), aspect);
  if (auto exit = useLevelOfDetail("play", flags, *avatar, standing, aspect, size->second)) return *exit;
  auto clipPath = resolveDataArgument(*clipFile);
  if (!clipPath) return fail("play", clipPath.error().message);
  auto overrides = mappingOverrides(flags);
  if (!overrides) return usageError("play", overrides.error().message);
  auto player = openPlayer(*avatar, *clipPath, *clipFile, *overrides);
  if (!player) return fail("play", player.error().message);
  if (to < 0.0 || to > player->duration()) to = player->duration();
  if (from > to) return usageError("play", "--from must lie between 0 and --to");
  const render::Timeline timeline{from, fps, std::size_t(std::floor((to - from) * fps)) + 1};

  auto gui = render::GuiSession::open();

  if (!gui) return fail("play", gui.error().message);
  auto renderer = render::OffscreenRenderer::create({size->first, size->second, 4});
  if (!renderer) return fail("play", renderer.error().message);
  if (auto loaded = (*renderer)->load(*avatar); !loaded) return fail("play", loaded.error().message);
  // The camera frames the whole performance, seen from the side when asked.
  const render::Camera camera = render::orbit(render::frameBox(player->extent(from, timeline.frames, fps), aspect), float(angle));
  // A name with an extension is a video (refused if no container has that extension); a folder
  // has none.
  const bool video = std::filesystem::path(*out).has_extension();
  auto sink = video ? plugins::openVideo(*out, {fps}) : render::pngFolder(*out);
  if (!sink) return fail("play", sink.error().message);
  model::AvatarFrame frame = model::restFrame(*avatar);
  std::optional<player::PerformanceMetrics> metrics;
  if (flags.has("metrics")) metrics.emplace(*avatar);
  auto evaluate = [&](double t, model::AvatarFrame& f) {
    player->evaluate(t, f);
    if (metrics) metrics->record(t, f, player->joints());
  };
  auto recorded = render::recordFrames(**renderer, camera, *draw, timeline, evaluate, frame, **sink,
                                       [](std::size_t done, std::size_t total) { reportProgress("frame", done, total); });
  if (!recorded) return fail("play", recorded.error().message);
  if (metrics)
    if (auto written = writeFileAtomically(*flags.get("metrics"), metrics->json(fps)); !written)
      return fail("play", written.error().message);
  if (flags.has("json")) {
    JsonWriter json;
    json.beginObject().key("clip").value(*clipFile).key("jointMap").value(player->jointMap()).key("mappedJoints").value(player->mappedJoints());
    const body::SkeletonReading& read = player->reading();
    json.key("convention").value(read.convention).key("byStructure").value(read.byStructure).key("upAxis").value(read.upAxis);
    json.key("unit").value(read.unit).key("leftOver").beginArray();
    for (const auto& j : read.leftOver) json.value(j);
    json.endArray();
    json.key("scale").value(player->scale()).key("frames").value(timeline.frames).key("fps").value(fps).key("out").value(*out);
    std::cout << json.endObject().text();
  } else {
    std::cout << *out << "  (" << timeline.frames << " frames, joint map " << player->jointMap() << ", scale " << player->scale() << ")\n";
  }
  return kExitOk;
}

}  // namespace avatara::cli
