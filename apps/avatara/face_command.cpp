// avatara face: pose the muscle face with an expression, a viseme or action units; render it,
// measure it, export it; or draw a contact sheet of every expression or viseme.
#include <cstdio>
#include <iostream>
#include <sstream>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "apps/avatara/command_line.h"
#include "render/contact_sheet.h"
#include "render/offscreen_renderer.h"
#include "runtime/face/face_metrics.h"
#include "runtime/core/angles.h"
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
    {"view", "face|bust|body", "camera preset (default face)"},
    {"size", "WxH", "picture size (default 800x800; a sheet cell 240x240)"},
    {"out", "FILE.png", "where to write the picture"},
    {"obj", "FILE.obj", "also write the deformed avatar as Wavefront OBJ"},
    {"json", "", "print measurements as JSON"},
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


QJsonValue toJson(const std::optional<float>& v) { return v ? QJsonValue(double(*v)) : QJsonValue(); }
QJsonValue toJson(const std::optional<glm::vec3>& v) {
  return v ? QJsonValue(QJsonArray{double(v->x), double(v->y), double(v->z)}) : QJsonValue();
}

QJsonObject describe(const face::FaceMeasurements& m, const face::FaceModel& face, const face::FacePose& pose) {
  QJsonArray regions;
  for (const auto& r : m.regions)
    regions.append(QJsonObject{{"region", QString::fromStdString(r.region)},
                               {"maxDisplacement", double(r.maxDisplacement)},
                               {"meanDisplacement", double(r.meanDisplacement)}});
  QJsonObject channels;
  for (std::size_t i = 0; i < face.rig.channelCount(); ++i)
    if (pose.values[i] != 0.0f) {
      const bool rotator = face.rig.rotator(i) != nullptr;
      channels[QString::fromStdString(face.rig.channelName(i))] = rotator ? degrees(double(pose.values[i])) : double(pose.values[i]);
    }
  return QJsonObject{{"units", "metre"},
                     {"regions", regions},
                     {"maxDisplacement", double(m.maxDisplacement)},
                     {"mouthCornerLeft", toJson(m.mouthCornerLeft)},
                     {"mouthCornerRight", toJson(m.mouthCornerRight)},
                     {"lipGap", toJson(m.lipGap)},
                     {"restLipGap", toJson(m.restLipGap)},
                     {"eyelidGapLeft", toJson(m.eyelidGapLeft)},
                     {"eyelidGapRight", toJson(m.eyelidGapRight)},
                     {"restEyelidGapLeft", toJson(m.restEyelidGapLeft)},
                     {"restEyelidGapRight", toJson(m.restEyelidGapRight)},
                     {"channels", channels}};
}

struct Renderer {
  render::GuiSession gui;
  std::unique_ptr<render::OffscreenRenderer> renderer;
};

Result<std::unique_ptr<Renderer>> makeRenderer(const model::Avatar& avatar, int width, int height) {
  auto r = std::make_unique<Renderer>();
  render::RenderOptions options;
  options.width = width;
  options.height = height;
  AVATARA_TRY(created, render::OffscreenRenderer::create(options));
  r->renderer = std::move(created);
  AVATARA_CHECK(r->renderer->load(avatar));
  return r;
}

int drawSheet(const model::Avatar& avatar, const face::FaceModel& face, const std::string& kind,
              const std::string& out, render::CameraPreset preset, std::pair<int, int> size) {
  std::vector<std::pair<std::string, face::FacePose>> poses;
  if (kind == "expressions") {
    poses.emplace_back("neutral", face.rig.neutral());
    for (std::size_t e = 0; e < face.knowledge.expressions.size(); ++e) {
      face::FaceBlend blend(face.rig, face.bound);
      blend.addExpression(e);
      poses.emplace_back(face.knowledge.expressions[e].name, blend.pose());
    }
  } else if (kind == "visemes") {
    for (std::size_t i = 0; i < face.knowledge.visemes.size(); ++i) {
      const face::Viseme& v = face.knowledge.visemes[i];
      face::FaceBlend blend(face.rig, face.bound);
      blend.addViseme(i);
      poses.emplace_back(std::to_string(v.id) + "  " + v.name + "  /" + v.english + "/", blend.pose());
    }
  } else {
    return usageError("face", "--sheet must be expressions or visemes");
  }
  auto r = makeRenderer(avatar, size.first, size.second);
  if (!r) return fail("face", r.error().message);
  const render::Camera camera = render::frameAvatar(avatar, preset, float(size.first) / float(size.second));
  model::AvatarFrame frame = model::restFrame(avatar);
  std::vector<render::SheetCell> cells;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    face::evaluate(avatar, face.rig, poses[i].second, frame);
    auto image = (*r)->renderer->render(frame, camera);
    if (!image) return fail("face", image.error().message);
    cells.push_back({std::move(image).value(), poses[i].first});
    reportProgress("rendering " + kind, i + 1, poses.size());
  }
  const int columns = kind == "visemes" ? 5 : 10;
  const render::Image sheet = render::composeContactSheet(
      cells, columns, avatar.name + " — " + (kind == "visemes" ? "the 20 visemes (paper, Table 1)" : "expressions"));
  if (auto written = render::writePng(sheet, out); !written) return fail("face", written.error().message);
  std::cout << out << "\n";
  return kExitOk;
}

}  // namespace

int runFace(const std::vector<std::string>& args) {
  auto flags = Flags::parse(args, kFlags);
  if (!flags) return usageError("face", flags.error().message);
  if (flags->wantsHelp()) {
    std::cout << usage("avatara face --avatar FILE (--expression NAME | --viseme N | --au LIST) [--intensity X]\n"
                       "                    [--out FILE.png] [--obj FILE.obj] [--json]\n"
                       "       avatara face --avatar FILE --sheet expressions|visemes --out FILE.png",
                       "Poses the avatar's muscle face and renders it (under xvfb-run -a without a display),\n"
                       "measures how far it moved, and writes the deformed avatar as OBJ.",
                       kFlags);
    return kExitOk;
  }
  const auto file = flags->get("avatar");
  if (!file || file->empty()) return usageError("face", "--avatar FILE is required");
  const int chosen = int(flags->has("expression")) + int(flags->has("viseme")) + int(flags->has("au")) + int(flags->has("sheet"));
  if (chosen != 1) return usageError("face", "give exactly one of --expression, --viseme, --au or --sheet");
  const auto preset = render::cameraPresetFromString(flags->get("view").value_or("face"));
  if (!preset) return usageError("face", "--view must be face, bust or body");
  const auto size = parseSize(flags->get("size").value_or(flags->has("sheet") ? "240x240" : "800x800"));
  if (!size) return usageError("face", "--size must be WxH with each side in 16..8192");
  float intensity = 1.0f;
  if (auto text = flags->get("intensity")) {
    if (!parseNumber(*text, intensity, 0.0, 2.0))
      return usageError("face", "--intensity must be a number in 0..2");
  }
  const auto out = flags->get("out");
  if (flags->has("sheet") && !out) return usageError("face", "--sheet needs --out FILE.png");
  if (!out && !flags->has("obj") && !flags->has("json")) return usageError("face", "give --out, --obj or --json");

  auto avatar = loadAvatarFile(*file);
  if (!avatar) return fail("face", avatar.error().message);
  auto face = face::loadFaceModel(*avatar);
  if (!face) return fail("face", face.error().message);
  if (flags->has("sheet")) return drawSheet(*avatar, *face, *flags->get("sheet"), *out, *preset, *size);

  face::FaceBlend blend(face->rig, face->bound);
  if (auto name = flags->get("expression")) {
    const auto e = face->bound.expression(*name);
    if (!e) return fail("face", "no expression '" + *name + "' in " + face->knowledge.expressionFile.string());
    blend.addExpression(*e, intensity);
  } else if (auto number = flags->get("viseme")) {
    int id = 0;
    const auto v = parseNumber(*number, id) ? face->bound.viseme(id) : std::nullopt;
    if (!v) return usageError("face", "--viseme must be a number in 1..20");
    blend.addViseme(*v, intensity);
  } else {
    auto units = parseActionUnits(*flags->get("au"));
    if (!units) return usageError("face", units.error().message);
    for (const auto& [id, w] : *units)
      if (!face->knowledge.findActionUnit(id))
        return fail("face", "AU" + std::to_string(id) + " is not defined in " + face->knowledge.actionUnitFile.string());
    blend.addActionUnits(*units, intensity);
  }
  const face::FacePose pose = blend.pose();
  const model::AvatarFrame rest = model::restFrame(*avatar);
  model::AvatarFrame frame = rest;
  face::evaluate(*avatar, face->rig, pose, frame);

  if (out) {
    auto r = makeRenderer(*avatar, size->first, size->second);
    if (!r) return fail("face", r.error().message);
    const render::Camera camera = render::frameAvatar(*avatar, *preset, float(size->first) / float(size->second));
    auto image = (*r)->renderer->render(frame, camera);
    if (!image) return fail("face", image.error().message);
    if (auto written = render::writePng(*image, *out); !written) return fail("face", written.error().message);
  }
  if (auto obj = flags->get("obj")) {
    const io::ExportSubject posed{.avatar = &*avatar, .frame = &frame};
    if (auto written = io::Exporters().named("obj")->write(posed, *obj); !written) return fail("face", written.error().message);
  }
  if (flags->has("json")) {
    const auto measured = face::measure(*avatar, *face, rest, frame);
    std::cout << QJsonDocument(describe(measured, *face, pose)).toJson(QJsonDocument::Indented).toStdString();
  } else if (out) {
    std::cout << *out << "\n";
  }
  return kExitOk;
}

}  // namespace avatara::cli
