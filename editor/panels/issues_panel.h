// The issues dock: what loading refused (the runtime's "file:line: problem" messages) and what
// the document would not save (values out of range, regions that select nothing). Activating
// an issue with a file and line opens the file there, read-only, with the line marked.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <QWidget>

class QListWidget;
class QListWidgetItem;

namespace avatara::editor {

class AvatarDocument;

class IssuesPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit IssuesPanel(QWidget* parent = nullptr);
  void setDocument(AvatarDocument* document);
  // A load that failed: shown until the next document opens.
  void showLoadError(const std::string& message);
  int count() const;
  QListWidget* list() const { return list_; }

 signals:
  void issuesChanged(int count);

 private:
  void reload();
  void open(QListWidgetItem* item);

  AvatarDocument* document_ = nullptr;
  std::vector<std::string> loadErrors_;
  QListWidget* list_;
};

// "file:line: message" → the file and line, if the message starts so.
struct SourcePlace {
  std::string file;
  int line = 0;
};
std::optional<SourcePlace> sourcePlaceOf(const std::string& message);

}  // namespace avatara::editor
