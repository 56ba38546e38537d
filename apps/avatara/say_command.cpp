// avatara say: the avatar speaks a sentence — espeak-ng synthesises it off this thread, its
// phoneme events become a viseme track (Cohen–Massaro blending), every frame of the muscle face
// is rendered offscreen, and ffmpeg muxes the frames with the speech into an mp4.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include "apps/avatara/command_line.h"
#include "plugins/espeak/espeak_engine.h"
#include "render/offscreen_renderer.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/player/avatar_evaluator.h"
#include "runtime/speech/viseme_track.h"

namespace avatara::cli {

namespace fs = std::filesystem;

namespace {

const std::vector<FlagSpec> kFlags = {
    {"avatar", "FILE", "avatar description with a <face> and <phonemes> maps"},
    {"text", "TEXT", "what to say (Mandarin in tone-numbered pinyin: \"ni3 hao3\")"},
    {"lang", "en|zh", "the language (default en)"},
    {"out", "FILE.mp4", "the video with sound"},
    {"wav", "FILE.wav", "also write the speech alone"},
    {"fps", "N", "frames per second (default 30)"},
    {"view", "face|bust", "camera preset (default face)"},
    {"size", "WxH", "frame size (default 640x640)"},
    {"json", "", "print the viseme track as JSON"},
};

}  // namespace

int runSay(const std::vector<std::string>& args) {
  auto flags = Flags::parse(args, kFlags);
  if (!flags) return usageError("say", flags.error().message);
  if (flags->wantsHelp()) {
    std::cout << usage("avatara say --avatar FILE --text \"...\" [--lang en|zh] --out FILE.mp4 [--wav FILE.wav] [--fps 30]",
                       "Makes the avatar say the text: speech from espeak-ng (voices en and cmn-latn-pinyin), lips\n"
                       "from its phoneme timings, rendered offscreen (xvfb-run -a without a display) and muxed with\n"
                       "the sound by ffmpeg.",
                       kFlags);
    return kExitOk;
  }
  const auto file = flags->get("avatar"), text = flags->get("text");
  if (!file || !text) return usageError("say", "--avatar and --text are required");
  const auto out = flags->get("out");
  if (!out && !flags->has("wav") && !flags->has("json")) return usageError("say", "give --out, --wav or --json");
  const std::string language = flags->get("lang").value_or("en");
  if (language != "en" && language != "zh") return usageError("say", "--lang must be en or zh");
  double fps = 30.0;
  if (auto v = flags->get("fps")) {
    auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), fps);
    if (ec != std::errc() || end != v->data() + v->size() || fps < 5.0 || fps > 120.0) return usageError("say", "--fps must be 5..120");
  }
  const auto preset = render::cameraPresetFromString(flags->get("view").value_or("face"));
  if (!preset || *preset == render::CameraPreset::Body) return usageError("say", "--view must be face or bust");
  const auto size = parseSize(flags->get("size").value_or("640x640"));
  if (!size) return usageError("say", "--size must be WxH");

  auto avatar = loadAvatarFile(*file);
  if (!avatar) return fail("say", avatar.error().message);
  const fs::path mapFile = avatar->phonemeMap(language);
  if (mapFile.empty()) return fail("say", *file + ": no <phonemes language=\"" + language + "\"> map");
  auto map = speech::loadPhonemeMap(mapFile);
  if (!map) return fail("say", map.error().message);
  auto face = face::loadFaceModel(*avatar);
  if (!face) return fail("say", face.error().message);

  // The engine runs on its own thread; loading the renderer goes on meanwhile.
  auto engine = plugins::EspeakEngine::create();
  if (!engine) return fail("say", engine.error().message);
  speech::TtsWorker tts(std::move(engine).value());
  auto pending = tts.submit({*text, language, false});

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

  auto spoken = pending.get();
  if (!spoken) return fail("say", spoken.error().message);
  speech::LipSyncOptions lipOptions;
  lipOptions.framesPerSecond = fps;
  const speech::VisemeTrack track = speech::lipSync(*spoken, *map, lipOptions);
  for (const auto& unknown : track.unmapped)
    std::cerr << "avatara say: warning: " << mapFile.string() << " does not map phoneme '" << unknown << "'; shown as neutral\n";

  if (auto wav = flags->get("wav"))
    if (auto written = speech::writeWav(*spoken, *wav); !written) return fail("say", written.error().message);

  if (out) {
    QTemporaryDir scratch;
    const fs::path folder = scratch.path().toStdString();
    const fs::path audio = folder / "speech.wav";
    if (auto written = speech::writeWav(*spoken, audio.string()); !written) return fail("say", written.error().message);
    // A little silence after the last word, so the mouth is seen to close.
    const std::size_t frames = std::size_t(std::ceil((spoken->duration() + 0.3) * fps));
    const render::Camera camera = render::frameAvatar(*avatar, *preset, float(size->first) / float(size->second));
    player::AvatarEvaluator evaluator(*avatar, &face->rig);
    model::AvatarFrame frame = model::restFrame(*avatar);
    for (std::size_t f = 0; f < frames; ++f) {
      face::FaceBlend blend(face->rig, face->knowledge);
      for (const auto& [viseme, weight] : track.weightsAt(double(f) / fps))
        if (const face::Viseme* v = face->knowledge.findViseme(viseme)) blend.addViseme(*v, weight);
      const face::FacePose pose = blend.pose();
      evaluator.evaluate(&pose, {}, frame);
      auto image = renderer->render(frame, camera);
      if (!image) return fail("say", image.error().message);
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05zu.png", f);
      if (auto written = render::writePng(*image, folder / name); !written) return fail("say", written.error().message);
      reportProgress("frame", f + 1, frames);
    }
    const std::string partial = *out + ".partial.mp4";
    QProcess ffmpeg;
    ffmpeg.start("ffmpeg", {"-y", "-loglevel", "error", "-framerate", QString::number(fps), "-i",
                            QString::fromStdString((folder / "frame_%05d.png").string()), "-i",
                            QString::fromStdString(audio.string()), "-c:v", "libx264", "-pix_fmt", "yuv420p", "-vf",
                            "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:a", "aac", QString::fromStdString(partial)});
    std::error_code ec;
    if (!ffmpeg.waitForFinished(-1) || ffmpeg.exitStatus() != QProcess::NormalExit || ffmpeg.exitCode() != 0) {
      fs::remove(partial, ec);
      return fail("say", *out + ": ffmpeg failed: " + ffmpeg.readAllStandardError().trimmed().toStdString());
    }
    fs::rename(partial, *out, ec);
    if (ec) return fail("say", *out + ": " + ec.message());
  }

  if (flags->has("json")) {
    QJsonArray segments;
    for (const auto& s : track.segments)
      segments.append(QJsonObject{{"viseme", s.viseme}, {"start", s.start}, {"end", s.end},
                                  {"phonemes", QString::fromStdString(s.phonemes)}});
    QJsonArray words;
    for (const auto& e : spoken->events)
      if (e.kind == speech::SpeechEventKind::Word)
        words.append(QJsonObject{{"time", spoken->seconds(e.sample)},
                                 {"text", QString::fromStdString(text->substr(std::size_t(std::max(e.textPosition - 1, 0)),
                                                                              std::size_t(std::max(e.textLength, 0))))}});
    std::cout << QJsonDocument(QJsonObject{{"language", QString::fromStdString(language)},
                                           {"voice", QString::fromStdString(plugins::EspeakEngine::voiceFor(language))},
                                           {"duration", spoken->duration()},
                                           {"sampleRate", spoken->sampleRate},
                                           {"words", words},
                                           {"visemes", segments}})
                     .toJson(QJsonDocument::Indented)
                     .toStdString();
  } else if (out) {
    std::cout << *out << "\n";
  }
  return kExitOk;
}

}  // namespace avatara::cli
