// The editor's window (Tiled's MainWindow): the viewport in the middle; docks for muscles,
// regions, the face's expressions and action units, issues and the undo history; menus and a
// tool bar for every action, each with a shortcut. Owns the open document, its autosave and
// its recovery after a crash.
#pragma once

#include <memory>

#include <QMainWindow>
#include <QStringList>

#include "editor/editor_state.h"

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QTimer;
class QUndoGroup;

namespace avatara::editor {

class AnnotationPanel;
class AvatarDocument;
class ClipsPanel;
class ExpressionPanel;
class MotionDocument;
class IssuesPanel;
class PreviewPanel;
class MusclePanel;
class RegionPanel;
class RotatorPanel;
class ToolManager;
class TransitionsPanel;
class Viewport;

struct EditorOptions {
  int autosaveSeconds = 60;  // of idle time after a change
};

class MainWindow final : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(EditorOptions options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens an avatar description; on failure the issues panel says why. Asks first when the
  // open document has unsaved changes.
  bool openFile(const QString& file);
  bool save();
  // Save As to a chosen description file (the dialog's answer, or a test's).
  bool saveAs(const QString& description);
  // File > Export: the saved avatar as an .avatara package (with the open unit database), glTF
  // binary (.glb) or VRM 1.0 (.vrm), by the file's extension, through the same library calls as
  // `avatara export`.
  bool exportTo(const QString& file);
  // False when the user cancelled.
  bool closeDocument();
  // The unit database beside the avatar, for annotation and the preview's gestures. False
  // (the Clips dock saying why) when it cannot be opened or made.
  bool openMotionDatabase(const QString& file);
  // A new database on the open avatar's biped, as `avatara db init --avatar` makes one.
  bool newMotionDatabase(const QString& file);

  AvatarDocument* document() const { return document_.get(); }
  EditorState* state() { return &state_; }
  Viewport* viewport() const { return viewport_; }
  ToolManager* tools() const { return tools_; }
  MusclePanel* musclePanel() const { return musclePanel_; }
  IssuesPanel* issuesPanel() const { return issuesPanel_; }
  PreviewPanel* previewPanel() const { return previewPanel_; }
  MotionDocument* motionDocument() const { return motion_.get(); }
  ClipsPanel* clipsPanel() const { return clipsPanel_; }
  AnnotationPanel* annotationPanel() const { return annotationPanel_; }
  TransitionsPanel* transitionsPanel() const { return transitionsPanel_; }
  QUndoGroup* undoGroup() const { return undoGroup_; }

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createActions();
  void createDocks();
  void setDocument(std::unique_ptr<AvatarDocument> document);
  void setMotionDocument(std::unique_ptr<MotionDocument> document);
  void offerRecovery();
  void autosave();
  void updateTitle();
  void rememberRecent(const QString& file);
  void fillRecentMenu();
  void showShortcuts();
  void showSymmetryReport();

  EditorOptions options_;
  EditorState state_;
  std::unique_ptr<AvatarDocument> document_;
  std::unique_ptr<MotionDocument> motion_;
  ToolManager* tools_;
  QUndoGroup* undoGroup_;
  Viewport* viewport_;
  MusclePanel* musclePanel_;
  RegionPanel* regionPanel_;
  RotatorPanel* rotatorPanel_;
  ExpressionPanel* expressionPanel_;
  IssuesPanel* issuesPanel_;
  PreviewPanel* previewPanel_;
  ClipsPanel* clipsPanel_;
  AnnotationPanel* annotationPanel_;
  TransitionsPanel* transitionsPanel_;
  QDockWidget* issuesDock_ = nullptr;
  QTimer* autosaveTimer_;
  QMenu* recentMenu_ = nullptr;
  QLabel* hover_;
  QLabel* level_;  // the level of detail drawn, and its triangles
};

}  // namespace avatara::editor
