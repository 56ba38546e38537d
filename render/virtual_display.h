// A display for drawing when the process has none: a private Xvfb (Mesa's llvmpipe renders in
// it), started on a free display number and stopped with this object. A command line tool run
// over ssh or in CI then draws without `xvfb-run`, and without Xvfb it says so in one line
// instead of Qt's abort.
#pragma once

#include <memory>

#include "runtime/core/result.h"

namespace avatara::render {

class VirtualDisplay {
 public:
  // Nothing to do (null) when $DISPLAY or $WAYLAND_DISPLAY is set or Qt is told its platform;
  // else starts Xvfb and points $DISPLAY at it.
  static Result<std::unique_ptr<VirtualDisplay>> startIfNeeded();
  ~VirtualDisplay();
  VirtualDisplay(const VirtualDisplay&) = delete;
  VirtualDisplay& operator=(const VirtualDisplay&) = delete;

 private:
  explicit VirtualDisplay(int pid) : pid_(pid) {}
  int pid_;
};

}  // namespace avatara::render
