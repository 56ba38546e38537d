// avatara rig: fit the biped to the avatar's body and keep the markers in its description.
// avatara play: retarget a motion-capture clip onto the avatar and render it to video or frames.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSaveFile>
#include <QTemporaryDir>
#include <pugixml.hpp>

#include "apps/avatara/command_line.h"
#include "apps/avatara/video.h"
#include "plugins/assimp/assimp_clip_importer.h"
#include "render/offscreen_renderer.h"
#include "runtime/body/bvh.h"
#include "runtime/body/retarget.h"
#include "runtime/body/rig.h"
#include "runtime/core/xml_file.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/player/avatar_evaluator.h"

namespace avatara::cli {

namespace fs = std::filesystem;

namespace {

const std::vector<FlagSpec> kRigFlags = {
    {"avatar", "FILE", "avatar description with a <skeleton>"},
    {"refit", "", "estimate the markers from the mesh again, replacing the ones written"},
    {"json", "", "print the result as JSON"},
};

const std::vector<FlagSpec> kPlayFlags = {
    {"avatar", "FILE", "avatar description with a <skeleton>"},
    {"clip", "FILE", "the motion to play: BVH, or anything assimp reads (FBX, glTF, ...)"},
    {"from", "S", "start time in the clip, seconds (default 0)"},
    {"to", "S", "end time in the clip, seconds (default: its end)"},
    {"fps", "N", "frames per second of the output (default 30)"},
    {"size", "WxH", "frame size (default 540x720)"},
    {"angle", "DEG", "camera turned this far about the vertical, toward the avatar's left (default 0: front)"},
    {"out", "FILE.mp4|DIR", "an H.264 video, or a folder for PNG frames"},
    {"json", "", "print what was played as JSON"},
};

// Replaces the <marker>s of the description's <skeleton> and writes the file atomically. The
// text is spliced, not re-serialised, so the author's layout and comments stay as they were.
Status writeMarkers(const fs::path& description, const body::Markers& markers) {
  std::ifstream in(description, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  pugi::xml_document doc;
  if (!doc.load_buffer(text.data(), text.size())) return errorAt(description.string(), "cannot re-read");
  const pugi::xml_node skeleton = doc.select_node("//skeleton").node();
  if (!skeleton) return errorAt(description.string(), "has no <skeleton> to keep markers in");
  const std::size_t open = std::size_t(skeleton.offset_debug());
  const std::size_t close = text.find("</skeleton>", open);
  if (close == std::string::npos) return errorAt(description.string(), "the <skeleton> must have a closing </skeleton>");
  const std::size_t lineStart = text.rfind('\n', close) + 1;
  const std::string closeIndent = text.substr(lineStart, close - lineStart);
  // The body of the element without its old markers.
  std::string body;
  std::size_t pos = text.find('\n', open) + 1;
  while (pos < lineStart) {
    const std::size_t end = text.find('\n', pos) + 1;
    const std::string line = text.substr(pos, end - pos);
    if (line.find("<marker ") == std::string::npos) body += line;
    pos = end;
  }
  for (const auto& [name, p] : markers) {
    char line[160];
    std::snprintf(line, sizeof line, "%s  <marker name=\"%s\" position=\"%.4f %.4f %.4f\"/>\n", closeIndent.c_str(),
                  name.c_str(), double(p.x), double(p.y), double(p.z));
    body += line;
  }
  const std::size_t bodyStart = text.find('\n', open) + 1;
  const std::string spliced = text.substr(0, bodyStart) + body + text.substr(lineStart);
  QSaveFile file(QString::fromStdString(description.string()));
  if (!file.open(QIODevice::WriteOnly) || file.write(spliced.data(), qint64(spliced.size())) != qint64(spliced.size()) ||
      !file.commit())
    return errorAt(description.string(), "cannot write: " + file.errorString().toStdString());
  return success();
}


}  // namespace

int runRig(const std::vector<std::string>& args) {
  auto flags = Flags::parse(args, kRigFlags);
  if (!flags) return usageError("rig", flags.error().message);
  if (flags->wantsHelp()) {
    std::cout << usage("avatara rig --avatar FILE [--refit] [--json]",
                       "Fits the biped template to the avatar's body: estimates the markers (ankles, knees, hips,\n"
                       "pelvis, chest, neck, head, shoulders, elbows, wrists, toes) from the mesh where the\n"
                       "description has none, computes Physique envelope weights, and writes the markers into the\n"
                       "description's <skeleton> so an animator can move them.",
                       kRigFlags);
    return kExitOk;
  }
  const auto file = flags->get("avatar");
  if (!file) return usageError("rig", "--avatar FILE is required");
  auto avatar = loadAvatarFile(*file);
  if (!avatar) return fail("rig", avatar.error().message);
  const body::Rig* rig = avatar->rig();
  if (!rig) return fail("rig", *file + ": no part has a <skeleton>");
  body::Markers markers = rig->markers;
  if (flags->has("refit")) {
    auto fitted = body::fitMarkers(avatar->findMesh(rig->mesh)->mesh);
    if (!fitted) return fail("rig", fitted.error().message);
    markers = *fitted;
  }
  if (auto written = writeMarkers(*file, markers); !written) return fail("rig", written.error().message);
  std::size_t counts[body::kMaxInfluences];
  for (std::size_t k = 0; k < body::kMaxInfluences; ++k) counts[k] = rig->weights.batches[k].vertices.size();
  if (flags->has("json")) {
    std::cout << QJsonDocument(QJsonObject{{"avatar", QString::fromStdString(*file)},
                                           {"joints", qint64(rig->skeleton.size())},
                                           {"markers", qint64(markers.size())},
                                           {"envelopes", qint64(rig->envelopes.size())},
                                           {"verticesByInfluenceCount", QJsonArray{qint64(counts[0]), qint64(counts[1]),
                                                                                   qint64(counts[2]), qint64(counts[3])}}})
                     .toJson(QJsonDocument::Indented)
                     .toStdString();
  } else {
    std::cout << "rigged " << rig->mesh << ": " << rig->skeleton.size() << " joints, " << rig->envelopes.size()
              << " envelopes; vertices with 1/2/3/4 influences: " << counts[0] << "/" << counts[1] << "/" << counts[2]
              << "/" << counts[3] << "\nmarkers written to " << *file << "\n";
  }
  return kExitOk;
}

int runPlay(const std::vector<std::string>& args) {
  auto flags = Flags::parse(args, kPlayFlags);
  if (!flags) return usageError("play", flags.error().message);
  if (flags->wantsHelp()) {
    std::cout << usage("avatara play --avatar FILE --clip FILE.bvh|.fbx|.gltf|... [--from S] [--to S] [--fps 30] --out FILE.mp4|DIR",
                       "Retargets the clip onto the avatar's biped (joint maps chosen by the clip's joint names),\n"
                       "skins the body and renders every frame offscreen (xvfb-run -a without a display); an .mp4\n"
                       "goes through ffmpeg, anything else is a folder of PNG frames.",
                       kPlayFlags);
    return kExitOk;
  }
  const auto file = flags->get("avatar"), clipFile = flags->get("clip"), out = flags->get("out");
  if (!file || !clipFile || !out) return usageError("play", "--avatar, --clip and --out are required");
  float from = 0.0f, to = -1.0f, fps = 30.0f, angle = 0.0f;
  if (auto v = flags->get("angle"); v && (!parseNumber(*v, angle) || std::abs(angle) > 360.0f)) return usageError("play", "--angle must be degrees");
  if (auto v = flags->get("from"); v && !parseNumber(*v, from)) return usageError("play", "--from must be seconds");
  if (auto v = flags->get("to"); v && !parseNumber(*v, to)) return usageError("play", "--to must be seconds");
  if (auto v = flags->get("fps"); v && (!parseNumber(*v, fps) || fps < 1.0f || fps > 240.0f)) return usageError("play", "--fps must be 1..240");
  const auto size = parseSize(flags->get("size").value_or("540x720"));
  if (!size) return usageError("play", "--size must be WxH");

  auto avatar = loadAvatarFile(*file);
  if (!avatar) return fail("play", avatar.error().message);
  const body::Rig* rig = avatar->rig();
  if (!rig) return fail("play", *file + ": no part has a <skeleton> to play motion on");
  if (avatar->jointMaps().empty()) return fail("play", *file + ": the <skeleton> names no joint-maps");
  auto maps = body::loadJointMaps(avatar->jointMaps());
  if (!maps) return fail("play", maps.error().message);
  auto clipPath = resolveDataArgument(*clipFile);
  if (!clipPath) return fail("play", clipPath.error().message);
  // BVH through our own parser; FBX, glTF, Collada and the rest through assimp.
  body::Skeleton sourceSkeleton;
  body::Clip source;
  if (fs::path(*clipPath).extension() == ".bvh" || fs::path(*clipPath).extension() == ".BVH") {
    auto motion = body::readBvh(*clipPath);
    if (!motion) return fail("play", motion.error().message);
    sourceSkeleton = motion->skeleton;
    source = motion->toClip(fs::path(*clipFile).stem().string());
  } else {
    auto imported = plugins::readClip(*clipPath);
    if (!imported) return fail("play", imported.error().message);
    sourceSkeleton = std::move(imported->skeleton);
    source = std::move(imported->clip);
  }
  const body::JointMap* map = body::chooseJointMap(*maps, sourceSkeleton);
  if (!map) return fail("play", *clipFile + ": no joint map in " + avatar->jointMaps().string() + " names this skeleton's joints");
  auto retargeted = body::retarget(sourceSkeleton, source, rig->skeleton, *map);
  if (!retargeted) return fail("play", retargeted.error().message);
  const body::Clip& clip = retargeted->clip;
  if (to < 0.0f || to > clip.duration()) to = clip.duration();
  if (from < 0.0f || from > to) return usageError("play", "--from must lie between 0 and --to");
  const std::size_t frames = std::size_t(std::floor((to - from) * fps)) + 1;

  // The camera frames the whole performance: the avatar's extent carried along its path.
  std::vector<body::JointPose> pose(clip.jointCount);
  std::vector<glm::mat4> joints(clip.jointCount);
  geometry::Aabb extent;
  const geometry::Aabb rest = avatar->bounds();
  for (std::size_t f = 0; f < frames; ++f) {
    clip.sample(from + float(f) / fps, pose);
    const glm::vec3 moved = pose[0].translation - rig->skeleton.joints[0].offset;
    extent.extend(rest.min + moved);
    extent.extend(rest.max + moved);
  }

  auto face = face::loadFaceModel(*avatar);
  player::AvatarEvaluator evaluator(*avatar, face ? &face->rig : nullptr);
  render::GuiSession gui;
  render::RenderOptions options;
  options.width = size->first;
  options.height = size->second;
  auto renderer = render::OffscreenRenderer::create(options);
  if (!renderer) return fail("play", renderer.error().message);
  if (auto loaded = (*renderer)->load(*avatar); !loaded) return fail("play", loaded.error().message);
  render::Camera camera = render::frameBox(extent, float(size->first) / float(size->second));
  if (angle != 0.0f) {
    // Orbit about the subject: the same distance, seen from the side.
    const glm::vec3 offset = camera.eye - camera.target;
    const float a = glm::radians(angle);
    camera.eye = camera.target + glm::vec3(offset.z * std::sin(a), offset.y, offset.z * std::cos(a));
  }

  const bool video = fs::path(*out).extension() == ".mp4";
  QTemporaryDir scratch;
  const fs::path folder = video ? fs::path(scratch.path().toStdString()) : fs::path(*out);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return fail("play", *out + ": cannot create the folder: " + ec.message());
  model::AvatarFrame frame = model::restFrame(*avatar);
  for (std::size_t f = 0; f < frames; ++f) {
    clip.sample(from + float(f) / fps, pose);
    body::localToModel(rig->skeleton, pose, joints);
    evaluator.evaluate(nullptr, joints, frame);
    auto image = (*renderer)->render(frame, camera);
    if (!image) return fail("play", image.error().message);
    if (auto written = render::writePng(*image, folder / frameName(f)); !written) return fail("play", written.error().message);
    reportProgress("frame", f + 1, frames);
  }
  if (video)
    if (auto encoded = encodeVideo(folder, double(fps), {}, *out); !encoded) return fail("play", encoded.error().message);
  if (flags->has("json")) {
    std::cout << QJsonDocument(QJsonObject{{"clip", QString::fromStdString(*clipFile)},
                                           {"jointMap", QString::fromStdString(map->name)},
                                           {"mappedJoints", qint64(retargeted->mappedJoints)},
                                           {"scale", double(retargeted->scale)},
                                           {"frames", qint64(frames)},
                                           {"fps", double(fps)},
                                           {"out", QString::fromStdString(*out)}})
                     .toJson(QJsonDocument::Indented)
                     .toStdString();
  } else {
    std::cout << *out << "  (" << frames << " frames, joint map " << map->name << ", scale " << retargeted->scale << ")\n";
  }
  return kExitOk;
}

}  // namespace avatara::cli
