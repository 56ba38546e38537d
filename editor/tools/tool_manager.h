// The tools of the viewport and the one in use: each as a checkable action (with its icon and
// shortcut) in one exclusive group, for the tool bar and the Tools menu.
#pragma once

#include <memory>
#include <vector>

#include <QObject>

class QAction;
class QActionGroup;

namespace avatara::editor {

class Tool;

class ToolManager : public QObject {
  Q_OBJECT

 public:
  explicit ToolManager(QObject* parent = nullptr);
  ~ToolManager() override;

  void add(std::unique_ptr<Tool> tool);
  Tool* current() const { return current_; }
  Tool* find(const QString& id) const;
  void select(const QString& id);
  QAction* action(const QString& id) const;
  const std::vector<QAction*>& actions() const { return actions_; }

 signals:
  void currentChanged(Tool* previous, Tool* current);

 private:
  std::vector<std::unique_ptr<Tool>> tools_;
  std::vector<QAction*> actions_;
  QActionGroup* group_;
  Tool* current_ = nullptr;
};

}  // namespace avatara::editor
