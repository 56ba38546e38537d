#include "editor/panels/issues_panel.h"

#include <filesystem>
#include <regex>

#include <QDialog>
#include <QFile>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QTextBlock>
#include <QVBoxLayout>

#include "editor/document/avatar_document.h"

namespace avatara::editor {

std::optional<SourcePlace> sourcePlaceOf(const std::string& message) {
  static const std::regex place(R"(^([^:\n]+):(\d+):)");
  std::smatch match;
  if (!std::regex_search(message, match, place)) return std::nullopt;
  std::error_code ec;
  if (!std::filesystem::exists(match[1].str(), ec)) return std::nullopt;
  return SourcePlace{match[1].str(), std::stoi(match[2].str())};
}

IssuesPanel::IssuesPanel(QWidget* parent) : QWidget(parent), list_(new QListWidget) {
  list_->setObjectName(QStringLiteral("issues"));
  list_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(list_);
  connect(list_, &QListWidget::itemActivated, this, &IssuesPanel::open);
}

void IssuesPanel::setDocument(AvatarDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  loadErrors_.clear();
  if (document_) connect(document_, &AvatarDocument::problemsChanged, this, &IssuesPanel::reload);
  reload();
}

void IssuesPanel::showLoadError(const std::string& message) {
  loadErrors_.push_back(message);
  reload();
}

int IssuesPanel::count() const { return list_->count(); }

void IssuesPanel::reload() {
  list_->clear();
  for (const std::string& error : loadErrors_) {
    auto* item = new QListWidgetItem(QString::fromStdString(error), list_);
    item->setForeground(QColor(230, 90, 90));
  }
  if (document_)
    for (const Problem& problem : document_->problems()) {
      auto* item = new QListWidgetItem(QString::fromStdString((problem.element.empty() ? "" : problem.element + ": ") + problem.message +
                                                              (problem.blocksSaving ? " (fix it before saving)" : "")),
                                       list_);
      item->setForeground(problem.blocksSaving ? QColor(230, 90, 90) : QColor(220, 170, 60));
    }
  emit issuesChanged(list_->count());
}

void IssuesPanel::open(QListWidgetItem* item) {
  const auto place = sourcePlaceOf(item->text().toStdString());
  if (!place) return;
  QFile file(QString::fromStdString(place->file));
  if (!file.open(QIODevice::ReadOnly)) return;
  auto* dialog = new QDialog(this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowTitle(QStringLiteral("%1:%2").arg(QString::fromStdString(place->file)).arg(place->line));
  auto* text = new QPlainTextEdit(QString::fromUtf8(file.readAll()));
  text->setObjectName(QStringLiteral("source"));
  text->setReadOnly(true);
  text->setLineWrapMode(QPlainTextEdit::NoWrap);
  QTextCursor cursor(text->document()->findBlockByNumber(place->line - 1));
  cursor.select(QTextCursor::LineUnderCursor);
  text->setTextCursor(cursor);
  auto* layout = new QVBoxLayout(dialog);
  layout->addWidget(text);
  dialog->resize(800, 500);
  dialog->show();
  text->centerCursor();
}

}  // namespace avatara::editor
