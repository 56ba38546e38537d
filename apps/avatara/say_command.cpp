// avatara say: the avatar speaks a sentence — espeak-ng synthesises it off this thread, its
// phoneme events become a viseme track (Cohen–Massaro blending), every frame of the muscle face
// is rendered offscreen, and ffmpeg muxes the frames with the speech into an mp4.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSaveFile>
#include <QTemporaryDir>

#include "apps/avatara/body_language.h"
#include "apps/avatara/command_line.h"
#include "apps/avatara/video.h"
#include "apps/avatara/performance.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/player/schedule_player.h"
#include "plugins/espeak/espeak_engine.h"
#include "render/offscreen_renderer.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/player/avatar_evaluator.h"
#include "runtime/speech/viseme_track.h"

namespace avatara::cli {

namespace fs = std::filesystem;

namespace {

Status writeSchedule(const pugi::xml_document& tree, const std::string& file) {
  std::ostringstream text;
  tree.save(text, "  ");
  QSaveFile out(QString::fromStdString(file));
  const std::string bytes = text.str();
  if (!out.open(QIODevice::WriteOnly) || out.write(bytes.data(), qint64(bytes.size())) != qint64(bytes.size()) || !out.commit())
    return errorAt(file, "cannot write: " + out.errorString().toStdString());
  return success();
}

}  // namespace

namespace {

std::vector<FlagSpec> sayFlags() {
  std::vector<FlagSpec> flags = kPerformanceFlags;
  flags.push_back({"out", "FILE.mp4", "the video with sound"});
  flags.push_back({"wav", "FILE.wav", "also write the speech alone"});
  flags.push_back({"schedule", "FILE.xml", "also write the control protocol"});
  flags.push_back({"view", "face|bust|body", "camera preset (default face; body shows the gestures)"});
  flags.push_back({"motion-db", "FILE", "a motion database (avatara db) to gesture from: the schedule's gestures are spliced onto the body"});
  flags.push_back({"size", "WxH", "frame size (default 640x640)"});
  flags.push_back({"json", "", "print the schedule's visemes and words as JSON"});
  return flags;
}

}  // namespace

int runSay(const std::vector<std::string>& args) {
  const auto kFlags = sayFlags();
  auto flags = Flags::parse(args, kFlags);
  if (!flags) return usageError("say", flags.error().message);
  if (flags->wantsHelp()) {
    std::cout << usage("avatara say --avatar FILE (--text \"...\" [--lang en|zh] | --script FILE.xml) --out FILE.mp4\n"
                       "                   [--wav FILE.wav] [--schedule FILE.xml] [--fps 30] [--view face|bust|body]\n"
                       "                   [--motion-db FILE.db]",
                       "Makes the avatar perform: the script goes through the pipeline of XML transducers (parse,\n"
                       "recommend, tts with espeak-ng, lipsync, compile), then every frame of the schedule is\n"
                       "rendered offscreen (xvfb-run -a without a display) and muxed with the sound by ffmpeg.",
                       kFlags);
    return kExitOk;
  }
  const auto file = flags->get("avatar");
  if (!file) return usageError("say", "--avatar FILE is required");
  auto request = performanceRequest(*flags);
  if (!request) return usageError("say", request.error().message);
  const auto out = flags->get("out");
  if (!out && !flags->has("wav") && !flags->has("json") && !flags->has("schedule"))
    return usageError("say", "give --out, --wav, --schedule or --json");
  const double fps = request->framesPerSecond;
  const auto preset = render::cameraPresetFromString(flags->get("view").value_or("face"));
  if (!preset) return usageError("say", "--view must be face, bust or body");
  const auto size = parseSize(flags->get("size").value_or("640x640"));
  if (!size) return usageError("say", "--size must be WxH");

  auto avatar = loadAvatarFile(*file);
  if (!avatar) return fail("say", avatar.error().message);
  auto face = face::loadFaceModel(*avatar);
  if (!face) return fail("say", face.error().message);
  auto builder = PerformanceBuilder::create(*avatar, *request);
  if (!builder) return fail("say", builder.error().message);
  if (auto submitted = (*builder)->submit(); !submitted) return fail("say", submitted.error().message);

  // The pipeline's stages work in their threads while the renderer is made.
  std::unique_ptr<render::GuiSession> gui;
  std::unique_ptr<render::OffscreenRenderer> renderer;
  if (out) {
    gui = std::make_unique<render::GuiSession>();
    render::RenderOptions options;
    options.width = size->first;
    options.height = size->second;
    auto created = render::OffscreenRenderer::create(options);
    if (!created) return fail("say", created.error().message);
    renderer = std::move(created).value();
    if (auto loaded = renderer->load(*avatar); !loaded) return fail("say", loaded.error().message);
  }
  auto job = (*builder)->wait("say");
  if (!job) return fail("say", job.error().message);
  auto schedule = pipeline::readSchedule(job->tree->document_element());
  if (!schedule) return fail("say", schedule.error().message);
  const speech::Speech& spoken = *job->audio;

  if (auto path = flags->get("schedule"))
    if (auto written = writeSchedule(*job->tree, *path); !written) return fail("say", written.error().message);
  if (auto wav = flags->get("wav"))
    if (auto written = speech::writeWav(spoken, *wav); !written) return fail("say", written.error().message);

  // A little silence after the last word, so the mouth is seen to close.
  const double length = std::max(schedule->duration, spoken.duration()) + 0.4;
  std::optional<BodyLanguage> gestures;
  if (auto db = flags->get("motion-db")) {
    auto realised = realiseGestures(*db, *schedule, length);
    if (!realised) return fail("say", realised.error().message);
    for (const std::string& function : realised->skipped)
      std::cerr << "avatara say: warning: " << *db << " has no unit for '" << function << "'; that gesture is left out\n";
    gestures = std::move(*realised);
  }
  // The video starts `lead` seconds before the speech when the body must prepare a gesture.
  const double lead = gestures ? gestures->lead : 0.0;
  const std::size_t frames = std::size_t(std::ceil((length + lead) * fps));

  if (out) {
    QTemporaryDir scratch;
    const fs::path folder = scratch.path().toStdString();
    const fs::path audio = folder / "speech.wav";
    speech::Speech delayed = spoken;
    delayed.samples.insert(delayed.samples.begin(), std::size_t(std::lround(lead * spoken.sampleRate)), std::int16_t(0));
    if (auto written = speech::writeWav(delayed, audio.string()); !written) return fail("say", written.error().message);
    const render::Camera camera = render::frameAvatar(*avatar, *preset, float(size->first) / float(size->second));
    player::AvatarEvaluator evaluator(*avatar, &face->rig);
    player::SchedulePlayer performer(*schedule, *face, avatar->rig());
    if (gestures) performer.setBodyMotion(gestures->splice.clip, gestures->skeleton, lead);
    model::AvatarFrame frame = model::restFrame(*avatar);
    std::vector<glm::mat4> joints;
    for (std::size_t f = 0; f < frames; ++f) {
      const double t = double(f) / fps - lead;
      const face::FacePose pose = performer.facePose(t);
      performer.jointsAt(t, joints);
      const player::SchedulePlayer::Gaze gaze = performer.gazeAt(t);
      evaluator.setGaze(gaze.yaw, gaze.pitch);
      evaluator.evaluate(&pose, joints, frame);
      auto image = renderer->render(frame, camera);
      if (!image) return fail("say", image.error().message);
      if (auto written = render::writePng(*image, folder / frameName(f)); !written) return fail("say", written.error().message);
      reportProgress("frame", f + 1, frames);
    }
    if (auto encoded = encodeVideo(folder, fps, audio, *out); !encoded) return fail("say", encoded.error().message);
  }

  if (flags->has("json")) {
    QJsonArray segments, words, expressions, head, gestureList;
    if (gestures)
      for (const auto& u : gestures->splice.units)
        gestureList.append(QJsonObject{{"function", QString::fromStdString(u.function)}, {"unit", u.unit},
                                       {"start", u.start - lead}, {"stroke", u.stroke - lead},
                                       {"requested", u.requested - lead}, {"end", u.end - lead}});
    else
      for (const auto& g : schedule->gestures)
        gestureList.append(QJsonObject{{"function", QString::fromStdString(g.kind)}, {"stroke", g.stroke}});
    for (const auto& s : schedule->visemes)
      segments.append(QJsonObject{{"viseme", s.viseme}, {"start", s.start}, {"end", s.end}, {"phonemes", QString::fromStdString(s.phonemes)}});
    for (const auto& w : schedule->words) words.append(QJsonObject{{"text", QString::fromStdString(w.text)}, {"start", w.start}, {"end", w.end}});
    for (const auto& e : schedule->expressions)
      expressions.append(QJsonObject{{"name", QString::fromStdString(e.name)}, {"peak", e.peak}, {"relax", e.relax}});
    for (const auto& h : schedule->head) head.append(QJsonObject{{"action", QString::fromStdString(h.kind)}, {"start", h.start}});
    std::cout << QJsonDocument(QJsonObject{{"language", QString::fromStdString(request->language)},
                                           {"lead", lead},
                                           {"duration", schedule->duration},
                                           {"sampleRate", spoken.sampleRate},
                                           {"words", words},
                                           {"visemes", segments},
                                           {"expressions", expressions},
                                           {"head", head},
                                           {"gestures", gestureList}})
                     .toJson(QJsonDocument::Indented)
                     .toStdString();
  } else if (out) {
    std::cout << *out << "\n";
  }
  return kExitOk;
}

int runSchedule(const std::vector<std::string>& args) {
  std::vector<FlagSpec> kFlags = kPerformanceFlags;
  kFlags.push_back({"out", "FILE.xml", "where to write the control protocol (default: standard output)"});
  kFlags.push_back({"stream", "", "sentence by sentence, in bounded memory, for long scripts"});
  auto flags = Flags::parse(args, kFlags);
  if (!flags) return usageError("schedule", flags.error().message);
  if (flags->wantsHelp()) {
    std::cout << usage("avatara schedule --avatar FILE (--text \"...\" [--lang en|zh] | --script FILE.xml) [--out FILE.xml]",
                       "Runs the script through the pipeline and writes only the XML control protocol\n"
                       "(docs/control-protocol.md).",
                       kFlags);
    return kExitOk;
  }
  const auto file = flags->get("avatar");
  if (!file) return usageError("schedule", "--avatar FILE is required");
  auto request = performanceRequest(*flags);
  if (!request) return usageError("schedule", request.error().message);
  auto avatar = loadAvatarFile(*file);
  if (!avatar) return fail("schedule", avatar.error().message);
  auto builder = PerformanceBuilder::create(*avatar, *request);
  if (!builder) return fail("schedule", builder.error().message);
  pugi::xml_document result;
  if (flags->has("stream")) {
    auto streamed = (*builder)->stream(result);
    if (!streamed) return fail("schedule", streamed.error().message);
  } else {
    if (auto submitted = (*builder)->submit(); !submitted) return fail("schedule", submitted.error().message);
    auto job = (*builder)->wait("schedule");
    if (!job) return fail("schedule", job.error().message);
    result.reset(*job->tree);
  }
  if (auto out = flags->get("out")) {
    if (auto written = writeSchedule(result, *out); !written) return fail("schedule", written.error().message);
    std::cout << *out << "\n";
  } else {
    result.save(std::cout, "  ");
  }
  return kExitOk;
}

}  // namespace avatara::cli
