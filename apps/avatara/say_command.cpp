// avatara say: the avatar performs a sentence or a script — scheduled through the pipeline,
// played by the runtime's PerformancePlayer (with gestures spliced from a motion database when
// one is given), recorded offscreen and streamed into ffmpeg with the speech.
#include <iostream>

#include "apps/avatara/antialias_flag.h"
#include "apps/avatara/camera_file.h"
#include "apps/avatara/command_line.h"
#include "apps/avatara/level_flag.h"
#include "apps/avatara/performance.h"
#include "apps/avatara/recorded_speech.h"
#include "runtime/core/xml_text.h"
#include "plugins/espeak/espeak_engine.h"
#include "plugins/ffmpeg/ffmpeg_video.h"
#include "render/contact_sheet.h"
#include "render/frame_recorder.h"
#include "render/offscreen_renderer.h"
#include "runtime/face/face_model.h"
#include "runtime/io/exporter.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/pipeline/control_protocol.h"
#include "runtime/core/atomic_file.h"
#include "runtime/player/performance_metrics.h"
#include "runtime/player/performance_player.h"

namespace avatara::cli {

namespace {

std::vector<FlagSpec> sayFlags() {
  std::vector<FlagSpec> flags = kPerformanceFlags;
  flags.insert(flags.end(), kRecordedSpeechFlags.begin(), kRecordedSpeechFlags.end());
  flags.insert(flags.end(), kPlayingFlags.begin(), kPlayingFlags.end());
  flags.push_back({"out", "FILE.mp4", "the video with sound"});
  flags.push_back({"wav", "FILE.wav", "also write the speech alone"});
  flags.push_back({"schedule", "FILE.xml|FILE.json", "also write the schedule (control protocol, or JSON)"});
  flags.push_back({"view", "face|bust|body", "camera preset (default face; body shows the gestures)"});
  flags.push_back({"size", "WxH", "frame size (default 640x640)"});
  flags.push_back(antialiasFlag("post-process; the stills of --strokes and --snapshot are multisampled"));
  flags.push_back(levelFlag());
  flags.push_back({"angle", "DEG", "camera turned this far about the vertical, toward the avatar's left (default 0: front; 90: its left side)"});
  flags.push_back({"strokes", "FILE.png", "also draw each gesture at its stroke, labelled, on one sheet (with --motion-db)"});
  flags.push_back({"snapshot", "FILE.png", "also draw one frame of the performance, at --at (the video's middle otherwise)"});
  flags.push_back({"at", "SECONDS", "the snapshot's time from the video's start (an exported animation's clock)"});
  flags.push_back({"camera-out", "FILE.json", "also write the camera of the pictures (eye, target, fov, near, far), to show an export the same way"});
  flags.push_back({"metrics", "FILE.json", "also write per-frame measures: lip and lid gaps, eyeball offsets, gaze, blinks (docs/performance-metrics.md)"});
  flags.push_back({"json", "", "print the schedule's visemes and words as JSON"});
  return flags;
}

const CommandHelp kHelp = {
    "avatara say --avatar FILE (--text \"...\" [--lang en|zh] | --script FILE.xml | --audio FILE --transcript TEXT)\n"
    "                   --out FILE.mp4\n"
    "                   [--wav FILE.wav] [--schedule FILE.xml] [--fps 30] [--view face|bust|body]\n"
    "                   [--motion-db FILE.db] [--metrics FILE.json] [--lod N|auto]",
    "Makes the avatar perform: the script goes through the pipeline of XML transducers (parse,\n"
    "recommend, tts with espeak-ng, lipsync, compile), then every frame of the schedule is\n"
    "rendered offscreen (xvfb-run -a without a display) and streamed into ffmpeg with the sound.\n"
    "With --audio the avatar speaks a recording instead, lip-synced from its transcript\n"
    "(docs/recorded-speech.md)."};

}  // namespace

int runSay(const std::vector<std::string>& args) {
  const auto kFlags = sayFlags();
  Flags flags;
  if (auto exit = parseCommand("say", args, kFlags, kHelp, flags)) return *exit;
  const auto file = flags.get("avatar"), out = flags.get("out");
  if (!file) return usageError("say", "--avatar FILE is required");
  if (out && !plugins::isVideoFile(*out))
    return usageError("say", "--out must be a video file ending in " + std::string(plugins::kVideoExtensions) + ", got '" + *out + "'");
  // A recording in place of the voice: its language and frame rate are all the request holds.
  const bool recording = flags.has("audio");
  auto request = [&]() -> Result<pipeline::ScheduleRequest> {
    if (!recording) return performanceRequest(flags);
    if (flags.has("text") || flags.has("script")) return Error{"--audio replaces --text and --script; give one of them"};
    pipeline::ScheduleRequest r;
    r.language = flags.get("lang").value_or("en");
    if (!numberFlag(flags, "fps", 5.0, 120.0, r.framesPerSecond)) return Error{"--fps must be 5..120"};
    return r;
  }();
  if (!request) return usageError("say", request.error().message);
  const auto strokes = flags.get("strokes");
  const auto snapshot = flags.get("snapshot");
  if (!out && !flags.has("wav") && !flags.has("json") && !flags.has("schedule") && !flags.has("metrics") && !strokes && !snapshot)
    return usageError("say", "give --out, --wav, --schedule, --strokes, --snapshot, --metrics or --json");
  if (flags.has("at") && !snapshot) return usageError("say", "--at is the time of a --snapshot");
  double at = -1.0;
  if (!numberFlag(flags, "at", 0.0, 3600.0, at)) return usageError("say", "--at must be seconds from the video's start, 0..3600");
  // Checked before anything is spoken; the speech's length comes later.
  if (auto checked = playingOptions(flags, 0.0); !checked) return usageError("say", checked.error().message);
  const auto preset = render::cameraPresetFromString(flags.get("view").value_or("face"));
  if (!preset) return usageError("say", "--view must be face, bust or body");
  const auto draw = drawOptionsFrom(flags, "say", "post-process");
  if (!draw) return kExitUsage;
  const auto size = parseSize(flags.get("size").value_or("640x640"));
  if (!size) return usageError("say", "--size must be WxH");
  double angle = 0.0;
  if (!numberFlag(flags, "angle", -360, 360, angle)) return usageError("say", "--angle must be degrees, -360..360");

  auto avatar = loadAvatarFile(*file);
  if (!avatar) return fail("say", avatar.error().message);
  const float aspect = float(size->first) / float(size->second);
  const render::Camera camera = render::orbit(render::frameAvatar(*avatar, *preset, aspect), float(angle));
  if (auto exit = useLevelOfDetail("say", flags, *avatar, camera, aspect, size->second)) return *exit;
  auto face = face::loadFaceModel(*avatar);
  if (!face) return fail("say", face.error().message);
  std::unique_ptr<plugins::EspeakEngine> engine;
  std::unique_ptr<pipeline::Scheduler> scheduler;
  if (!recording) {
    auto created = plugins::EspeakEngine::create();
    if (!created) return fail("say", created.error().message);
    engine = std::move(created).value();
    request->recordings = recordingReader(*avatar);
    auto made = pipeline::Scheduler::create(*avatar, *engine, *request);
    if (!made) return fail("say", made.error().message);
    scheduler = std::move(made).value();
    if (auto submitted = scheduler->submit(); !submitted) return fail("say", submitted.error().message);
  }

  // The pipeline's stages work in their threads while the renderer is made.
  std::unique_ptr<render::GuiSession> gui;
  std::unique_ptr<render::OffscreenRenderer> renderer;
  if (out || strokes || snapshot) {
    auto session = render::GuiSession::open();
    if (!session) return fail("say", session.error().message);
    gui = std::move(session).value();
    auto created = render::OffscreenRenderer::create({size->first, size->second, 4});
    if (!created) return fail("say", created.error().message);
    renderer = std::move(created).value();
    if (auto loaded = renderer->load(*avatar); !loaded) return fail("say", loaded.error().message);
  }
  std::shared_ptr<const pipeline::Schedule> scheduled;
  std::shared_ptr<const speech::Speech> audio;
  if (recording) {
    auto recorded = recordedSpeech(flags, *avatar, request->language, request->framesPerSecond);
    if (!recorded) return fail("say", recorded.error().message);
    scheduled = recorded->schedule, audio = recorded->audio;
  } else {
    auto job = scheduler->wait();
    if (!job) return fail("say", job.error().message);
    printWarnings("say", job->warnings);
    scheduled = job->schedule, audio = job->audio;
  }
  const speech::Speech& spoken = *audio;

  player::PerformancePlayer performance(*avatar, &*face, *scheduled, *playingOptions(flags, spoken.duration()));
  if (auto exit = spliceGestures("say", flags, *avatar, performance)) return *exit;
  const io::ExportSubject subject{.schedule = scheduled.get(), .bodyLanguage = performance.bodyLanguage(),
                                  .language = request->language, .sampleRate = spoken.sampleRate};
  if (auto path = flags.get("schedule"))
    if (auto written = io::Exporters().write(subject, *path); !written) return fail("say", written.error().message);
  if (auto wav = flags.get("wav"))
    if (auto written = speech::writeWav(spoken, *wav); !written) return fail("say", written.error().message);

  const double fps = request->framesPerSecond;
  const auto metricsFile = flags.get("metrics");
  std::optional<player::PerformanceMetrics> metrics;
  if (metricsFile) metrics.emplace(*avatar);
  if (out) {
    const render::Timeline timeline{performance.begin(), fps, performance.frameCount(fps)};
    // The video starts `lead` seconds before the speech when the body must prepare a gesture.
    auto video = plugins::openVideo(*out, {fps, &spoken, performance.lead(), double(timeline.frames) / fps});
    if (!video) return fail("say", video.error().message);
    model::AvatarFrame frame = model::restFrame(*avatar);
    auto evaluate = [&](double t, model::AvatarFrame& f) {
      performance.evaluate(t, f);
      if (metrics) metrics->record(t, performance, f);
    };
    auto recorded = render::recordFrames(*renderer, camera, *draw, timeline, evaluate, frame, **video,
                                         [](std::size_t done, std::size_t total) { reportProgress("frame", done, total); });
    if (!recorded) return fail("say", recorded.error().message);
  } else if (metrics) {
    model::AvatarFrame frame = model::restFrame(*avatar);
    for (std::size_t i = 0, n = performance.frameCount(fps); i < n; ++i) {
      const double t = performance.timeOfFrame(i, fps);
      performance.evaluate(t, frame);
      metrics->record(t, performance, frame);
    }
  }
  if (metrics)
    if (auto written = writeFileAtomically(*metricsFile, metrics->json(fps, performance.blinks())); !written)
      return fail("say", written.error().message);
  if (strokes) {
    // Each gesture at its stroke, in schedule order, with its function and word beneath.
    std::vector<render::SheetCell> cells;
    model::AvatarFrame frame = model::restFrame(*avatar);
    const auto& schedule = performance.schedule();
    for (const pipeline::ScheduledMovement& g : schedule.gestures) {
      performance.evaluate(g.stroke, frame);
      auto image = renderer->render(frame, camera);
      if (!image) return fail("say", image.error().message);
      // The function, and the word when both fit beneath a cell.
      std::string label = g.kind;
      for (const auto& w : schedule.words)
        if (w.start <= g.stroke + 1e-6 && g.stroke < w.end && label.size() + w.text.size() <= 18)
          label += " \u201c" + w.text + "\u201d";
      cells.push_back({std::move(image).value(), label});
      reportProgress("stroke", cells.size(), schedule.gestures.size());
    }
    if (cells.empty()) return fail("say", "the schedule has no gesture to draw for --strokes");
    const int columns = int(std::min<std::size_t>(cells.size(), 5));
    if (auto written = render::writePng(render::composeContactSheet(cells, columns), *strokes); !written)
      return fail("say", written.error().message);
  }
  if (auto cameraFile = flags.get("camera-out"))
    if (auto written = writeCameraFile(camera, *cameraFile); !written) return fail("say", written.error().message);
  if (snapshot) {
    // On the video's clock, which starts `lead` before the speech, as an exported animation's does.
    if (at < 0.0) at = 0.5 * performance.duration();
    if (at > performance.duration())
      return fail("say", "--at " + xml_text::number(at) + " is past the performance's end (" + xml_text::number(performance.duration()) + " s)");
    model::AvatarFrame frame = model::restFrame(*avatar);
    performance.evaluate(performance.begin() + at, frame);
    auto image = renderer->render(frame, camera);
    if (!image) return fail("say", image.error().message);
    if (auto written = render::writePng(*image, *snapshot); !written) return fail("say", written.error().message);
  }
  if (flags.has("json")) std::cout << io::scheduleJson(subject);
  else if (out) std::cout << *out << "\n";
  return kExitOk;
}

}  // namespace avatara::cli
