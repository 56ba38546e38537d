#include "render/contact_sheet.h"

#include <algorithm>

#include <QFont>
#include <QFontMetrics>
#include <QImage>
#include <QPainter>

namespace avatara::render {

Image composeContactSheet(const std::vector<SheetCell>& cells, int columns, const std::string& title) {
  Image sheet;
  if (cells.empty() || columns < 1) return sheet;
  const int cellW = cells.front().image.width, cellH = cells.front().image.height;
  const int labelH = std::max(18, cellH / 9);
  const int titleH = title.empty() ? 0 : 2 * labelH;
  const int rows = (int(cells.size()) + columns - 1) / columns;
  QImage canvas(columns * cellW, titleH + rows * (cellH + labelH), QImage::Format_RGBA8888);
  canvas.fill(QColor(59, 64, 71));
  QPainter painter(&canvas);
  painter.setRenderHint(QPainter::TextAntialiasing);
  QFont font("DejaVu Sans");
  font.setPixelSize(labelH * 2 / 3);
  painter.setFont(font);
  painter.setPen(QColor(235, 235, 235));
  if (!title.empty()) {
    QFont big = font;
    big.setPixelSize(labelH);
    painter.setFont(big);
    painter.drawText(QRect(0, 0, canvas.width(), titleH), Qt::AlignCenter, QString::fromStdString(title));
    painter.setFont(font);
  }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const int x = int(i % columns) * cellW, y = titleH + int(i / columns) * (cellH + labelH);
    const Image& img = cells[i].image;
    const QImage view(img.rgba.data(), img.width, img.height, img.width * 4, QImage::Format_RGBA8888);
    painter.drawImage(QPoint(x, y), view);
    // A label wider than its cell is drawn smaller, down to half size, rather than cut at the
    // cell's edges.
    const QString label = QString::fromStdString(cells[i].label);
    QFont fitted = font;
    const int room = cellW - std::max(4, cellW / 40);
    for (int size = font.pixelSize(); size > font.pixelSize() / 2; --size) {
      fitted.setPixelSize(size);
      if (QFontMetrics(fitted).horizontalAdvance(label) <= room) break;
    }
    painter.setFont(fitted);
    painter.drawText(QRect(x, y + cellH, cellW, labelH), Qt::AlignCenter, label);
  }
  painter.end();
  sheet.width = canvas.width();
  sheet.height = canvas.height();
  sheet.rgba.assign(canvas.constBits(), canvas.constBits() + canvas.sizeInBytes());
  return sheet;
}

}  // namespace avatara::render
