// avatara render: one still of an avatar in its rest pose, offscreen, to a PNG.
#include <charconv>
#include <iostream>

#include "apps/avatara/antialias_flag.h"
#include "apps/avatara/command_line.h"
#include "apps/avatara/level_flag.h"
#include "plugins/openmesh/levels_of_detail.h"
#include "render/contact_sheet.h"
#include "render/offscreen_renderer.h"
#include "runtime/model/level_of_detail.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::cli {

namespace {

const std::vector<FlagSpec> kFlags = {
    {"avatar", "FILE", "avatar description (XML)"},
    {"view", "face|bust|body", "camera preset (default face)"},
    {"size", "WxH", "image size in pixels (default 1280x720)"},
    {"samples", "N", "multisampling samples, 0 for none (default 4)"},
    antialiasFlag("multisample"),
    levelFlag(),
    {"levels", "", "draw every level of detail instead, close up on the face and whole, labelled, on one sheet"},
    {"out", "FILE.png", "where to write the picture"},
};


const CommandHelp kHelp = {
    "avatara render --avatar FILE [--view face|bust|body] [--size WxH] [--antialias multisample|post-process|none]\n"
    "                      [--lod N|auto | --levels] --out FILE.png",
    "Renders the avatar in its rest pose offscreen (OpenGL 3.3 core; under Xvfb when there\n"
    "is no display: xvfb-run -a avatara render ...) and writes a PNG."};

// Every level side by side: the face close up above, the whole body below, each cell the
// size asked for, labelled with its share and triangle count.
Result<render::Image> drawLevels(render::OffscreenRenderer& renderer, const model::Avatar& avatar,
                                 const render::RenderOptions& options, const render::DrawOptions& draw) {
  AVATARA_TRY(levels, plugins::makeLevels(avatar));
  std::vector<render::SheetCell> faces, bodies;
  const float aspect = float(options.width) / float(options.height);
  for (std::size_t l = 0; l < levels.size(); ++l) {
    AVATARA_CHECK(renderer.load(levels[l]));
    const model::AvatarFrame frame = model::restFrame(levels[l]);
    const std::string share = "level " + std::to_string(l) + " (" + std::to_string(int(model::kLevelShares[l] * 100.0f + 0.5f)) + " %)";
    const std::string triangles = std::to_string(levels[l].triangleCount()) + " triangles";
    AVATARA_TRY(face, renderer.render(frame, render::frameAvatar(levels[l], render::CameraPreset::Face, aspect), draw));
    AVATARA_TRY(body, renderer.render(frame, render::frameAvatar(levels[l], render::CameraPreset::Body, aspect), draw));
    faces.push_back({std::move(face), share});
    bodies.push_back({std::move(body), triangles});
    reportProgress("level", l + 1, levels.size());
  }
  faces.insert(faces.end(), std::make_move_iterator(bodies.begin()), std::make_move_iterator(bodies.end()));
  return render::composeContactSheet(faces, int(levels.size()), "Levels of detail of " + avatar.name);
}

}  // namespace

int runRender(const std::vector<std::string>& args) {
  Flags flags;
  if (auto exit = parseCommand("render", args, kFlags, kHelp, flags)) return *exit;
  const auto file = flags.get("avatar");
  if (!file || file->empty()) return usageError("render", "--avatar FILE is required");
  const auto out = flags.get("out");
  if (!out || out->empty()) return usageError("render", "--out FILE.png is required");
  const auto preset = render::cameraPresetFromString(flags.get("view").value_or("face"));
  if (!preset) return usageError("render", "--view must be face, bust or body");
  const auto size = parseSize(flags.get("size").value_or("1280x720"));
  if (!size) return usageError("render", "--size must be WxH with each side in 16..8192, e.g. 1280x720");
  render::RenderOptions options;
  options.width = size->first;
  options.height = size->second;
  if (auto samples = flags.get("samples")) {
    if (!parseNumber(*samples, options.samples, 0, 16))
      return usageError("render", "--samples must be an integer in 0..16");
  }

  const auto draw = drawOptionsFrom(flags, "render", "multisample");
  if (!draw) return kExitUsage;

  auto avatar = loadAvatarFile(*file);
  if (!avatar) return fail("render", avatar.error().message);

  const float aspect = float(options.width) / float(options.height);
  const render::Camera camera = render::frameAvatar(*avatar, *preset, aspect);
  const bool sheet = flags.has("levels");
  if (sheet && flags.has("lod")) return usageError("render", "--levels draws every level; give it or --lod, not both");
  if (auto exit = useLevelOfDetail("render", flags, *avatar, camera, aspect, options.height)) return *exit;

  auto gui = render::GuiSession::open();

  if (!gui) return fail("render", gui.error().message);
  auto renderer = render::OffscreenRenderer::create(options);
  if (!renderer) return fail("render", renderer.error().message);
  if (auto loaded = (*renderer)->load(*avatar); !loaded) return fail("render", loaded.error().message);
  const model::AvatarFrame frame = model::restFrame(*avatar);
  auto image = sheet ? drawLevels(**renderer, *avatar, options, *draw) : (*renderer)->render(frame, camera, *draw);
  if (!image) return fail("render", image.error().message);
  if (auto written = render::writePng(*image, *out); !written) return fail("render", written.error().message);
  std::cout << *out << "\n";
  return kExitOk;
}

}  // namespace avatara::cli
