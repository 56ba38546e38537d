#include "editor/tools/tool_manager.h"

#include <QAction>
#include <QActionGroup>

#include "editor/tools/tool.h"

namespace avatara::editor {

ToolManager::ToolManager(QObject* parent) : QObject(parent), group_(new QActionGroup(this)) { group_->setExclusive(true); }

ToolManager::~ToolManager() = default;

void ToolManager::add(std::unique_ptr<Tool> tool) {
  auto* action = new QAction(tool->icon(), tool->name(), group_);
  action->setCheckable(true);
  action->setShortcut(tool->shortcut());
  action->setStatusTip(tool->statusText());
  action->setToolTip(QStringLiteral("%1 (%2)").arg(tool->name(), tool->shortcut().toString()));
  action->setData(tool->id());
  Tool* raw = tool.get();
  connect(action, &QAction::triggered, this, [this, raw] { select(raw->id()); });
  tools_.push_back(std::move(tool));
  actions_.push_back(action);
  if (!current_) select(raw->id());
}

Tool* ToolManager::find(const QString& id) const {
  for (const auto& tool : tools_)
    if (tool->id() == id) return tool.get();
  return nullptr;
}

QAction* ToolManager::action(const QString& id) const {
  for (QAction* action : actions_)
    if (action->data().toString() == id) return action;
  return nullptr;
}

void ToolManager::select(const QString& id) {
  Tool* tool = find(id);
  if (!tool || tool == current_) return;
  Tool* previous = current_;
  current_ = tool;
  if (QAction* a = action(id)) a->setChecked(true);
  emit currentChanged(previous, current_);
}

}  // namespace avatara::editor
