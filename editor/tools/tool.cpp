#include "editor/tools/tool.h"

#include <QFont>
#include <QPainter>
#include <QPixmap>

namespace avatara::editor {

Tool::Tool(QString id, QString name, QKeySequence shortcut, QString statusText)
    : id_(std::move(id)), name_(std::move(name)), shortcut_(std::move(shortcut)), statusText_(std::move(statusText)) {}

// No icon theme is guaranteed on a bare Debian: an icon drawn from the tool's initial.
QIcon Tool::icon() const {
  QPixmap pixmap(32, 32);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setBrush(QColor(70, 110, 160));
  painter.setPen(Qt::NoPen);
  painter.drawRoundedRect(QRectF(2, 2, 28, 28), 6, 6);
  painter.setPen(Qt::white);
  QFont font = painter.font();
  font.setBold(true);
  font.setPixelSize(18);
  painter.setFont(font);
  // The shortcut's key: unique among the tools, and it teaches the shortcut.
  painter.drawText(QRectF(0, 0, 32, 32), Qt::AlignCenter, shortcut_.isEmpty() ? name_.left(1) : shortcut_.toString());
  return QIcon(pixmap);
}

}  // namespace avatara::editor
