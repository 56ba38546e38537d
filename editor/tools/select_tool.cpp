#include "editor/tools/select_tool.h"

#include <QMouseEvent>

#include "editor/editor_state.h"

namespace avatara::editor {

SelectTool::SelectTool()
    : Tool(QStringLiteral("select"), QStringLiteral("Select"), QKeySequence(Qt::Key_S),
           QStringLiteral("Click a muscle to select it; drag its handles to edit it; drag elsewhere to orbit")) {}

bool SelectTool::mousePressed(ToolContext& context, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return false;
  if (drag_.begin(context, event->position())) return true;
  const std::string hit = muscleAt(context, event->position());
  if (hit.empty()) return false;
  context.state->selectMuscle(hit);
  return true;
}

bool SelectTool::mouseMoved(ToolContext& context, QMouseEvent* event) {
  if (!drag_.active()) return false;
  drag_.move(context, event->position());
  return true;
}

bool SelectTool::mouseReleased(ToolContext&, QMouseEvent*) {
  drag_.end();
  return true;
}

}  // namespace avatara::editor
