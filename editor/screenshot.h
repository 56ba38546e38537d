// A picture of the editor as an animator sees it, for the README and docs/editor.md: the
// window with an avatar open, a muscle selected with its gizmo and influence overlay, and the
// face deformed by its contraction. `avatara-editor --screenshot` and `make demo` use it.
#pragma once

#include <QString>

#include "runtime/core/result.h"

namespace avatara::editor {

struct ScreenshotRequest {
  QString avatar;
  QString png;
  QString muscle;           // empty: none selected
  float contraction = 0.0f;
  QString tool;             // a tool's id (select, muscle, brush); empty: select
  QString region;           // the region to select (shown as the brush paints it)
  QString joint;            // the joint to select (its skin weights shown by the marker tool)
  QString view;             // face, bust, body, left or right; empty: the face (or the muscle)
  QString say;              // a sentence performed in the preview dock (English), shown at `at`
  double at = -1.0;         // seconds into it; negative: the middle
  QString motionDb;         // the unit database opened beside the avatar (the preview's gestures)
  QString annotateClip;     // a clip of it (id or name) on the annotation timeline, at `at` (default: its first stroke)
  int level = 0;            // the level of detail drawn (Viewport::kAutomaticLevel: by size)
  int width = 1400, height = 900;
};

// Needs a QApplication; shows the window while it draws.
Status takeScreenshot(const ScreenshotRequest& request);

}  // namespace avatara::editor
