#include "editor/commands/recover_command.h"

namespace avatara::editor {

RecoverCommand::RecoverCommand(AvatarDocument* document, AvatarDocument::Recovered recovered)
    : QUndoCommand(QStringLiteral("Recover unsaved changes")),
      document_(document),
      layoutBefore_(document->layout()),
      expressionsBefore_(document->face().knowledge.expressions),
      visemesBefore_(document->face().knowledge.visemes),
      markersBefore_(document->markers()),
      landmarksBefore_(document->landmarks()),
      recovered_(std::move(recovered)) {}

void RecoverCommand::redo() {
  if (recovered_.layout) document_->replaceLayout(*recovered_.layout);
  if (recovered_.expressions) document_->replaceExpressions(*recovered_.expressions);
  if (recovered_.visemes) document_->replaceVisemes(*recovered_.visemes);
  if (recovered_.markers)
    for (const auto& [name, position] : *recovered_.markers) document_->replaceMarker(name, position);
  if (recovered_.landmarks)
    for (const model::Landmark& landmark : *recovered_.landmarks) document_->replaceLandmark(landmark);
}

void RecoverCommand::undo() {
  if (recovered_.layout) document_->replaceLayout(layoutBefore_);
  if (recovered_.expressions) document_->replaceExpressions(expressionsBefore_);
  if (recovered_.visemes) document_->replaceVisemes(visemesBefore_);
  if (recovered_.markers)
    for (const auto& [name, position] : markersBefore_) document_->replaceMarker(name, position);
  if (recovered_.landmarks)
    for (const model::Landmark& landmark : landmarksBefore_) document_->replaceLandmark(landmark);
}

}  // namespace avatara::editor
