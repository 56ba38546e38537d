// avatara face: pose the muscle face with an expression, a viseme or action units; render it,
// measure it, export it; or draw a contact sheet of every expression or viseme.
#include <iostream>
#include <sstream>

#include "apps/avatara/camera_file.h"
#include "apps/avatara/command_line.h"
#include "render/face_sheet.h"
#include "render/offscreen_renderer.h"
#include "runtime/core/atomic_file.h"
#include "runtime/core/json_writer.h"
#include "runtime/core/nearest_names.h"
#include "runtime/face/face_metrics.h"
#include "runtime/face/face_model.h"
#include "runtime/io/exporter.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::cli {

namespace {

const std::vector<FlagSpec> kFlags = {
    {"avatar", "FILE", "avatar description (XML) with a <face>"},
    {"expression", "NAME", "a named expression of the knowledge base"},
    {"viseme", "N", "one of the 20 visemes (1..20)"},
    {"au", "LIST", "action units with intensities, e.g. 12:0.8,6:0.5"},
    {"intensity", "X", "scale of the expression, viseme or AUs (default 1)"},
    {"sheet", "expressions|visemes", "draw a labelled contact sheet of all of them"},
    {"list", "expressions|visemes|aus", "list the knowledge base's expressions, visemes or action units"},
    {"view", "face|bust|body", "camera preset (default face)"},
    {"size", "WxH", "picture size (default 800x800; a sheet cell 240x240)"},
    {"out", "FILE.png", "where to write the picture"},
    {"obj", "FILE.obj", "also write the deformed avatar as Wavefront OBJ"},
    {"json", "", "print measurements as JSON"},
    {"camera-out", "FILE.json", "also write the camera of the picture (eye, target, fov, near, far), to show an export the same way"},
};

Result<face::ActionUnitWeights> parseActionUnits(const std::string& text) {
  face::ActionUnitWeights weights;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    const auto colon = item.find(':');
    int id = 0;
    float value = 1.0f;
    const std::string idText = item.substr(0, colon);
    bool good = parseNumber(idText, id);
    if (good && colon != std::string::npos) good = parseNumber(item.substr(colon + 1), value, 0.0, 1.0);
    if (!good) return Error{"--au expects AU:intensity pairs like 12:0.8,6:0.5 (intensity in 0..1), got '" + item + "'"};
    weights[id] += value;
  }
  if (weights.empty()) return Error{"--au needs at least one action unit"};
  return weights;
}

// The knowledge base's entries, one per line (name and what it is), or as JSON.
int listKnowledge(const face::FaceKnowledge& k, const std::string& what, bool asJson) {
  JsonWriter json;
  json.beginArray();
  const auto entry = [&](const std::string& key, const std::string& about) {
    if (asJson) json.beginObject().key("name").value(key).key("about").value(about).endObject();
    else std::cout << key << (about.empty() ? "" : "\t" + about) << "\n";
  };
  if (what == "expressions")
    for (const face::Expression& e : k.expressions) entry(e.name, e.description);
  if (what == "visemes")
    for (const face::Viseme& v : k.visemes)
      entry(std::to_string(v.id), v.name + (v.english.empty() ? "" : ", English " + v.english) + (v.mandarin.empty() ? "" : ", Mandarin " + v.mandarin));
  if (what == "aus")
    for (const face::ActionUnit& a : k.actionUnits) entry(std::to_string(a.id), a.name);
  json.endArray();
  if (asJson) std::cout << json.text();
  return kExitOk;
}

// The blend the flags ask for, or an exit code.
std::optional<int> blendFromFlags(const Flags& flags, const face::FaceModel& face, float intensity, face::FaceBlend& blend) {
  if (auto name = flags.get("expression")) {
    const auto e = face.bound.expression(*name);
    if (!e) {
      std::vector<std::string> known;
      for (const face::Expression& x : face.knowledge.expressions) known.push_back(x.name);
      return fail("face", "no expression '" + *name + "' in " + face.knowledge.expressionFile.string() + didYouMean(*name, known) +
                              " (avatara face --list expressions)");
    }
    blend.addExpression(*e, intensity);
  } else if (auto number = flags.get("viseme")) {
    int id = 0;
    const auto v = parseNumber(*number, id) ? face.bound.viseme(id) : std::nullopt;
    if (!v) return usageError("face", "--viseme must be a number in 1..20");
    blend.addViseme(*v, intensity);
  } else {
    auto units = parseActionUnits(*flags.get("au"));
    if (!units) return usageError("face", units.error().message);
    for (const auto& [id, w] : *units)
      if (!face.bound.actionUnit(id)) return fail("face", "AU" + std::to_string(id) + " is not defined in " + face.knowledge.actionUnitFile.string());
    blend.addActionUnits(*units, intensity);
  }
  return std::nullopt;
}

const CommandHelp kHelp = {
    "avatara face --avatar FILE (--expression NAME | --viseme N | --au LIST) [--intensity X]\n"
    "                    [--out FILE.png] [--obj FILE.obj] [--json]\n"
    "       avatara face --avatar FILE --sheet expressions|visemes --out FILE.png\n"
    "       avatara face --avatar FILE --list expressions|visemes|aus [--json]",
    "Poses the avatar's muscle face and renders it (under xvfb-run -a without a display),\n"
    "measures how far it moved, and writes the deformed avatar as OBJ."};

}  // namespace

int runFace(const std::vector<std::string>& args) {
  Flags flags;
  if (auto exit = parseCommand("face", args, kFlags, kHelp, flags)) return *exit;
  const auto file = flags.get("avatar"), out = flags.get("out");
  if (!file || file->empty()) return usageError("face", "--avatar FILE is required");
  if (auto list = flags.get("list")) {
    if (*list != "expressions" && *list != "visemes" && *list != "aus") return usageError("face", "--list must be expressions, visemes or aus");
    auto avatar = loadAvatarFile(*file);
    if (!avatar) return fail("face", avatar.error().message);
    auto face = face::loadFaceModel(*avatar);
    if (!face) return fail("face", face.error().message);
    return listKnowledge(face->knowledge, *list, flags.has("json"));
  }
  const int chosen = int(flags.has("expression")) + int(flags.has("viseme")) + int(flags.has("au")) + int(flags.has("sheet"));
  if (chosen != 1) return usageError("face", "give exactly one of --expression, --viseme, --au, --sheet or --list");
  const auto preset = render::cameraPresetFromString(flags.get("view").value_or("face"));
  if (!preset) return usageError("face", "--view must be face, bust or body");
  const auto size = parseSize(flags.get("size").value_or(flags.has("sheet") ? "240x240" : "800x800"));
  if (!size) return usageError("face", "--size must be WxH with each side in 16..8192");
  float intensity = 1.0f;
  if (!numberFlag(flags, "intensity", 0.0, 2.0, intensity)) return usageError("face", "--intensity must be a number in 0..2");
  const auto sheet = flags.has("sheet") ? render::faceSheetFromString(*flags.get("sheet")) : std::nullopt;
  if (flags.has("sheet") && !sheet) return usageError("face", "--sheet must be expressions or visemes");
  if (sheet && !out) return usageError("face", "--sheet needs --out FILE.png");
  if (!out && !flags.has("obj") && !flags.has("json")) return usageError("face", "give --out, --obj or --json");

  auto avatar = loadAvatarFile(*file);
  if (!avatar) return fail("face", avatar.error().message);
  auto face = face::loadFaceModel(*avatar);
  if (!face) return fail("face", face.error().message);
  face::FaceBlend blend(face->rig, face->bound);
  if (!sheet)
    if (auto exit = blendFromFlags(flags, *face, intensity, blend)) return *exit;
  const face::FacePose pose = blend.pose();
  const model::AvatarFrame rest = model::restFrame(*avatar);
  model::AvatarFrame frame = rest;
  face::evaluate(*avatar, face->rig, pose, frame);

  if (out) {
    auto gui = render::GuiSession::open();
    if (!gui) return fail("face", gui.error().message);
    auto renderer = render::OffscreenRenderer::create({size->first, size->second, 4});
    if (!renderer) return fail("face", renderer.error().message);
    if (auto loaded = (*renderer)->load(*avatar); !loaded) return fail("face", loaded.error().message);
    const render::Camera camera = render::frameAvatar(*avatar, *preset, float(size->first) / float(size->second));
    if (auto cameraFile = flags.get("camera-out"))
      if (auto written = writeCameraFile(camera, *cameraFile); !written) return fail("face", written.error().message);
    auto image = sheet ? render::drawFaceSheet(**renderer, *avatar, *face, *sheet, camera,
                                               [&](std::size_t done, std::size_t total) { reportProgress("rendering " + *flags.get("sheet"), done, total); })
                       : (*renderer)->render(frame, camera);
    if (!image) return fail("face", image.error().message);
    if (auto written = render::writePng(*image, *out); !written) return fail("face", written.error().message);
  }
  if (auto obj = flags.get("obj")) {
    const io::ExportSubject posed{.avatar = &*avatar, .frame = &frame};
    if (auto written = io::Exporters().named("obj")->write(posed, *obj); !written) return fail("face", written.error().message);
  }
  if (flags.has("json") && !sheet) std::cout << face::toJson(face::measure(*avatar, *face, rest, frame), face->rig, pose);
  else if (out) std::cout << *out << "\n";
  return kExitOk;
}

}  // namespace avatara::cli
