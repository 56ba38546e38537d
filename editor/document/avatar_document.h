// An avatar open in the editor: its description, the muscle layout it names (as the file holds
// it: one side of each mirrored pair), and that layout mirrored and bound to the meshes as the
// runtime plays it. Every change goes through a QUndoCommand (editor/commands) that calls the
// replace* functions below; the document rebinds the face and says what changed, so that
// views update the one muscle or region instead of reloading everything.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QString>

#include "runtime/core/result.h"
#include "runtime/face/face_model.h"
#include "runtime/body/rig.h"
#include "runtime/model/avatar.h"
#include "runtime/model/landmark_writer.h"

class QUndoStack;

namespace avatara::editor {

// Something the runtime would refuse or an author would regret, found while editing.
struct Problem {
  std::string element;  // the muscle or region it is about
  std::string message;
  bool blocksSaving = true;  // false: a warning (the runtime accepts it, an author may not mean it)
};

class AvatarDocument : public QObject {
  Q_OBJECT

 public:
  // Loads the description, its meshes and its face; errors are the runtime's "file:line: ...".
  static Result<std::unique_ptr<AvatarDocument>> open(const std::filesystem::path& description);
  ~AvatarDocument() override;

  const std::filesystem::path& descriptionPath() const { return description_; }
  const std::filesystem::path& layoutPath() const { return layoutPath_; }
  QString displayName() const;

  const model::Avatar& avatar() const { return *avatar_; }
  // The layout as its file holds it, which is what is saved.
  const face::MuscleLayout& layout() const { return layout_; }
  // The layout with its mirrored partners, bound, with the knowledge bases: what plays.
  const face::FaceModel& face() const { return face_; }
  std::size_t faceMesh() const { return face_.rig.faceMesh(); }

  QUndoStack* undoStack() const { return undo_; }
  bool isModified() const;

  // The muscle of the file that a (possibly derived) muscle follows, and whether it is derived.
  struct Owner {
    std::string name;
    bool mirrored = false;
  };
  std::optional<Owner> ownerOf(const std::string& muscle) const;
  const face::LinearMuscleSpec* findLinear(const std::string& name) const;
  // The same for rotators (the right eyelid follows the left).
  std::optional<Owner> rotatorOwner(const std::string& rotator) const;
  // Linear muscles of the bound face (both sides), with the name of the file's muscle each
  // follows: what a view lists and draws.
  const std::vector<face::LinearMuscleSpec>& boundLinear() const { return face_.layout.linear; }
  // A name not yet used by any muscle or rotator, from `stem` ("muscle" → "muscle_3_left").
  std::string freeName(const std::string& stem, face::Side side) const;

  // Values the runtime would refuse (Rs ≥ Rf, Ω outside (0°, 180°), a region that selects
  // nothing) and the problems binding found; saving refuses while any remain.
  std::vector<Problem> problems() const;

  // For commands: put a muscle (by name) to `spec`, insert it at `index`, or remove it.
  void replaceLinear(const std::string& name, const std::optional<face::LinearMuscleSpec>& spec,
                     std::optional<std::size_t> index = std::nullopt);
  void replaceRegion(const std::string& name, const std::optional<face::NamedRegion>& region);
  void replaceLayout(const face::MuscleLayout& layout);
  // An expression put to `expression`, added (at `index`) or removed; expressions based on it
  // follow it.
  void replaceExpression(const std::string& name, const std::optional<face::Expression>& expression,
                         std::optional<std::size_t> index = std::nullopt);
  void replaceExpressions(const std::vector<face::Expression>& expressions);
  const face::Expression* findExpression(const std::string& name) const { return face_.knowledge.findExpression(name); }
  std::optional<std::size_t> expressionIndex(const std::string& name) const;
  // One of the 20 visemes put to `viseme` (its action units and channels); the table keeps
  // its visemes, so there is no adding or removing.
  void replaceViseme(const face::Viseme& viseme);
  void replaceVisemes(const std::vector<face::Viseme>& visemes);
  const face::Viseme* findViseme(int id) const { return face_.knowledge.findViseme(id); }
  const std::filesystem::path& visemesPath() const { return face_.knowledge.visemeFile; }
  void replaceRotator(const std::string& name, const face::RotatorSpec& spec);
  void replaceSphincter(const std::string& name, const face::SphincterSpec& spec);
  const face::RotatorSpec* findRotator(const std::string& name) const;

  // The body: the markers the biped is fitted to, and the rig fitted to them (null without a
  // <skeleton>). Moving a marker changes the markers only; refit() fits the biped again and
  // recomputes the skin weights.
  const body::Rig* rig() const { return rig_.get(); }
  const body::Markers& markers() const { return markers_; }
  void replaceMarker(const std::string& name, const glm::vec3& position);
  // The description's landmarks (the nose tip, the mouth corners...), as edited.
  const std::vector<model::Landmark>& landmarks() const { return landmarks_; }
  const model::Landmark* findLandmark(const std::string& name) const;
  void replaceLandmark(const model::Landmark& landmark);
  Status refit();
  bool rigIsStale() const { return rigStale_; }
  const face::SphincterSpec* findSphincter(const std::string& name) const;
  std::optional<std::size_t> linearIndex(const std::string& name) const;

  // Writes the layout into its file and, if they changed, the expressions and visemes into
  // theirs, each atomically, keeping the files' text where nothing changed.
  Status save();
  // Save As: the avatar copied to `description` (another name, any folder; see
  // model::copyDescription: its own files go along, shared ones stay), the edits saved into
  // the copy, and the document from then on the copy's. The original keeps its last save.
  Status saveAs(const std::filesystem::path& description);
  const std::filesystem::path& expressionsPath() const { return face_.knowledge.expressionFile; }

  // Autosave: the layout beside its file under another name, never over it; found on the next
  // open after a crash.
  std::filesystem::path recoveryPath() const;
  std::filesystem::path expressionsRecoveryPath() const;
  std::filesystem::path visemesRecoveryPath() const;
  // Moved markers and landmarks: a copy of the description beside it with them written in.
  std::filesystem::path descriptionRecoveryPath() const;
  Status writeRecovery() const;
  // Recovery files that differ from what was loaded, read; none when there are none.
  struct Recovered {
    std::optional<face::MuscleLayout> layout;
    std::optional<std::vector<face::Expression>> expressions;
    std::optional<std::vector<face::Viseme>> visemes;
    std::optional<body::Markers> markers;
    std::optional<std::vector<model::Landmark>> landmarks;
    bool empty() const { return !layout && !expressions && !visemes && !markers && !landmarks; }
  };
  Recovered pendingRecovery() const;
  void discardRecovery() const;

 signals:
  void muscleChanged(const QString& name);
  void markersChanged();
  void landmarksChanged();
  void rigChanged();
  void expressionChanged(const QString& name);  // empty: several
  void visemeChanged(int id);                   // 0: several
  void regionChanged(const QString& name);
  void layoutChanged();  // several things at once (recovery, mirroring)
  // The face was rebound: every evaluated pose is out of date.
  void faceRebound();
  void modifiedChanged(bool modified);
  void problemsChanged();
  void pathsChanged();  // saved as another file: the description and the files it owns moved

 private:
  AvatarDocument();
  void rebind();
  void rebindKnowledge();
  bool expressionsChanged() const;
  static bool sameExpressions(const std::vector<face::Expression>& a, const std::vector<face::Expression>& b);
  bool landmarksMoved(const std::vector<model::Landmark>& since) const;
  // An error naming the first problem that blocks saving, if any.
  Status savable() const;
  static bool sameVisemes(const std::vector<face::Viseme>& a, const std::vector<face::Viseme>& b);
  bool rebindInPlace(const face::LinearMuscleSpec& before, const face::LinearMuscleSpec& after);

  std::filesystem::path description_, layoutPath_;
  std::unique_ptr<model::Avatar> avatar_;
  face::MuscleLayout layout_;
  // The layout file as opened: saves are spliced into this text, so that an element changed
  // and changed back is written as it was, whatever was saved in between.
  std::string openedText_;
  face::MuscleLayout openedLayout_;
  std::string openedExpressionsText_;
  std::vector<face::Expression> openedExpressions_, savedExpressions_;
  std::string openedVisemesText_;
  std::vector<face::Viseme> openedVisemes_, savedVisemes_;
  std::shared_ptr<const body::Rig> rig_;
  body::Markers markers_, savedMarkers_;
  std::vector<model::Landmark> landmarks_, savedLandmarks_, openedLandmarks_;
  std::vector<model::LandmarkPoint> openedLandmarkPoints_;
  bool rigStale_ = false;
  face::FaceModel face_;
  std::string bindProblem_;
  QUndoStack* undo_ = nullptr;
};

}  // namespace avatara::editor
