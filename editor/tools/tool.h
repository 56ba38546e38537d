// A viewport tool (Tiled's AbstractTool): what a click and a drag mean while it is chosen, how
// it draws its handles, and how it presents itself (id, name, icon, shortcut, cursor, status
// text). A tool that does not use an event leaves it to the viewport's navigation.
#pragma once

#include <QCursor>
#include <QIcon>
#include <QKeySequence>
#include <QString>

class QMouseEvent;
class QPainter;

namespace avatara::editor {

class AvatarDocument;
class EditorState;
class Viewport;

struct ToolContext {
  AvatarDocument* document = nullptr;
  EditorState* state = nullptr;
  Viewport* viewport = nullptr;
};

class Tool {
 public:
  Tool(QString id, QString name, QKeySequence shortcut, QString statusText);
  virtual ~Tool() = default;

  const QString& id() const { return id_; }
  const QString& name() const { return name_; }
  const QKeySequence& shortcut() const { return shortcut_; }
  const QString& statusText() const { return statusText_; }
  virtual QIcon icon() const;
  virtual QCursor cursor() const { return Qt::ArrowCursor; }

  virtual void activate(ToolContext&) {}
  virtual void deactivate(ToolContext&) {}
  // True when the event was used.
  virtual bool mousePressed(ToolContext&, QMouseEvent*) { return false; }
  virtual bool mouseMoved(ToolContext&, QMouseEvent*) { return false; }
  virtual bool mouseReleased(ToolContext&, QMouseEvent*) { return false; }
  // Over the rendered avatar, after the selection's gizmos.
  virtual void paint(ToolContext&, QPainter&) {}

 private:
  QString id_, name_;
  QKeySequence shortcut_;
  QString statusText_;
};

}  // namespace avatara::editor
