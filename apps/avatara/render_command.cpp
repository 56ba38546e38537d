// avatara render: one still of an avatar in its rest pose, offscreen, to a PNG.
#include <charconv>
#include <iostream>

#include "apps/avatara/antialias_flag.h"
#include "apps/avatara/command_line.h"
#include "apps/avatara/level_flag.h"
#include "render/offscreen_renderer.h"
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
    {"out", "FILE.png", "where to write the picture"},
};


const CommandHelp kHelp = {
    "avatara render --avatar FILE [--view face|bust|body] [--size WxH] [--antialias multisample|post-process|none]\n"
    "                      [--lod N|auto] --out FILE.png",
    "Renders the avatar in its rest pose offscreen (OpenGL 3.3 core; under Xvfb when there\n"
    "is no display: xvfb-run -a avatara render ...) and writes a PNG."};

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
  if (auto exit = useLevelOfDetail("render", flags, *avatar, camera, aspect, options.height)) return *exit;

  auto gui = render::GuiSession::open();

  if (!gui) return fail("render", gui.error().message);
  auto renderer = render::OffscreenRenderer::create(options);
  if (!renderer) return fail("render", renderer.error().message);
  if (auto loaded = (*renderer)->load(*avatar); !loaded) return fail("render", loaded.error().message);
  const model::AvatarFrame frame = model::restFrame(*avatar);
  auto image = (*renderer)->render(frame, camera, *draw);
  if (!image) return fail("render", image.error().message);
  if (auto written = render::writePng(*image, *out); !written) return fail("render", written.error().message);
  std::cout << *out << "\n";
  return kExitOk;
}

}  // namespace avatara::cli
