#include "editor/document/avatar_document.h"

#include <cstdio>
#include <limits>

#include <algorithm>
#include <fstream>
#include <iterator>

#include <QFileInfo>
#include <glm/geometric.hpp>
#include <QUndoStack>

#include "plugins/assimp/assimp_importer.h"
#include "runtime/core/angles.h"
#include "runtime/core/atomic_file.h"
#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"
#include "runtime/core/xml_text.h"
#include "runtime/core/data_path.h"
#include "runtime/face/knowledge_writer.h"
#include "runtime/face/muscle_layout_writer.h"
#include "runtime/body/biped.h"
#include "runtime/model/avatar_description.h"
#include "runtime/model/description_copy.h"
#include "package/package.h"
#include "runtime/model/landmark_writer.h"
#include "runtime/model/marker_writer.h"

namespace avatara::editor {

namespace fs = std::filesystem;

AvatarDocument::AvatarDocument() : undo_(new QUndoStack(this)) {
  connect(undo_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

AvatarDocument::~AvatarDocument() = default;

Result<std::unique_ptr<AvatarDocument>> AvatarDocument::open(const fs::path& description) {
  const plugins::AssimpImporter importer;
  // A description, or an .avatara package: then the document is its mounted description
  // (<package>/avatar.xml), which Save As writes out as an editable folder.
  AVATARA_TRY(avatar, package::loadAvatar(description, importer, DataSearchPath::fromEnvironment()));
  std::unique_ptr<AvatarDocument> document(new AvatarDocument);
  document->description_ = package::isPackageFile(description) ? avatar.description : description;
  document->avatar_ = std::make_unique<model::Avatar>(std::move(avatar));
  AVATARA_TRY(face, face::loadFaceModel(*document->avatar_));
  document->layoutPath_ = face.layout.file;
  // loadFaceModel mirrors; the document keeps the file's own layout to save.
  AVATARA_TRY(layout, face::loadMuscleLayout(face.layout.file));
  document->layout_ = layout;
  document->openedLayout_ = std::move(layout);
  // The texts the saves merge into, read as the loaders read them (bounded, never throwing).
  AVATARA_TRY(layoutText, readFileBounded(face.layout.file, limits::kMaxDescriptionBytes, "a muscle layout"));
  document->openedText_ = std::move(layoutText);
  AVATARA_TRY(expressionsText, readFileBounded(face.knowledge.expressionFile, limits::kMaxDescriptionBytes, "expressions"));
  document->openedExpressionsText_ = std::move(expressionsText);
  document->openedExpressions_ = face.knowledge.expressions;
  document->savedExpressions_ = face.knowledge.expressions;
  AVATARA_TRY(visemesText, readFileBounded(face.knowledge.visemeFile, limits::kMaxDescriptionBytes, "visemes"));
  document->openedVisemesText_ = std::move(visemesText);
  document->openedVisemes_ = document->savedVisemes_ = face.knowledge.visemes;
  for (const model::Part& part : document->avatar_->parts)
    if (part.motion.rig) document->rig_ = part.motion.rig;
  if (document->rig_) document->markers_ = document->savedMarkers_ = document->rig_->markers;
  for (const model::Part& part : document->avatar_->parts)
    document->landmarks_.insert(document->landmarks_.end(), part.geometry.landmarks.begin(), part.geometry.landmarks.end());
  document->savedLandmarks_ = document->openedLandmarks_ = document->landmarks_;
  document->openedLandmarkPoints_ = model::readLandmarkPoints(description);
  document->face_ = std::move(face);
  return document;
}

QString AvatarDocument::displayName() const {
  return QString::fromStdString(avatar_->name.empty() ? description_.filename().string() : avatar_->name);
}

bool AvatarDocument::isModified() const { return !undo_->isClean(); }

std::optional<AvatarDocument::Owner> AvatarDocument::ownerOf(const std::string& muscle) const {
  if (findLinear(muscle)) return Owner{muscle, false};
  for (const face::LinearMuscleSpec& spec : layout_.linear)
    if (spec.mirror == muscle && spec.side != face::Side::Centre) return Owner{spec.muscle.name, true};
  return std::nullopt;
}

std::optional<AvatarDocument::Owner> AvatarDocument::rotatorOwner(const std::string& rotator) const {
  if (findRotator(rotator)) return Owner{rotator, false};
  for (const face::RotatorSpec& spec : layout_.rotators)
    if (spec.mirror == rotator && spec.side != face::Side::Centre) return Owner{spec.rotator.name, true};
  return std::nullopt;
}

const face::LinearMuscleSpec* AvatarDocument::findLinear(const std::string& name) const {
  const auto index = linearIndex(name);
  return index ? &layout_.linear[*index] : nullptr;
}

std::optional<std::size_t> AvatarDocument::linearIndex(const std::string& name) const {
  for (std::size_t i = 0; i < layout_.linear.size(); ++i)
    if (layout_.linear[i].muscle.name == name) return i;
  return std::nullopt;
}

std::string AvatarDocument::freeName(const std::string& stem, face::Side side) const {
  const std::string suffix = side == face::Side::Left ? "_left" : side == face::Side::Right ? "_right" : "";
  auto used = [&](const std::string& name) {
    return face_.rig.channel(name).has_value() || face_.rig.channel(face::mirroredName(name)).has_value() ||
           ownerOf(name).has_value();
  };
  for (int n = 1;; ++n) {
    const std::string name = stem + "_" + std::to_string(n) + suffix;
    if (!used(name)) return name;
  }
}

std::vector<Problem> AvatarDocument::problems() const {
  std::vector<Problem> found;
  for (const face::LinearMuscleSpec& spec : layout_.linear) {
    const face::LinearMuscle& m = spec.muscle;
    auto add = [&](const std::string& message) { found.push_back({m.name, message}); };
    if (m.attachment == m.insertion) add("the attachment and the insertion are the same point");
    if (!(m.zoneAngle > 0.0f && m.zoneAngle < kPiF)) add("the zone angle must be in (0°, 180°)");
    if (!(m.innerRadius > 0.0f)) add("the inner radius Rs must be positive");
    if (!(m.outerRadius > m.innerRadius)) add("the outer radius Rf must exceed the inner radius Rs");
    if (!(m.elasticity >= 0.0f)) add("the elasticity K must not be negative");
    if (!spec.region.empty() && !layout_.findRegion(spec.region)) add("names region '" + spec.region + "', which is not in the layout");
  }
  if (!bindProblem_.empty()) found.push_back({"", bindProblem_});
  // A muscle placed outside the region it is restricted to moves nothing where it is.
  const geometry::Mesh& skin = avatar_->meshAt(faceMesh())->mesh;
  for (const face::LinearMuscleSpec& spec : face_.layout.linear) {
    const auto channel = face_.rig.channel(spec.muscle.name);
    const face::BoundField* field = channel ? face_.rig.field(*channel) : nullptr;
    if (!field) continue;
    if (field->vertices.empty()) {
      found.push_back({spec.muscle.name, "moves no vertex: its zone of influence misses the skin" +
                                             (spec.region.empty() ? std::string() : " or its region '" + spec.region + "'"),
                       false});
      continue;
    }
    if (spec.region.empty()) continue;
    std::uint32_t nearest = 0;
    for (std::uint32_t v = 1; v < skin.positions.size(); ++v)
      if (glm::distance(skin.positions[v], spec.muscle.insertion) < glm::distance(skin.positions[nearest], spec.muscle.insertion))
        nearest = v;
    if (!std::binary_search(field->vertices.begin(), field->vertices.end(), nearest))
      found.push_back({spec.muscle.name, "its insertion lies outside its region '" + spec.region + "', which it cannot move", false});
  }
  return found;
}

void AvatarDocument::rebind() {
  face::MuscleLayout mirrored = layout_;
  face::mirrorPartners(mirrored);
  auto rig = face::FaceRig::bind(mirrored, *avatar_);
  if (!rig) {
    // The old face keeps playing; the problem is listed until an edit resolves it.
    bindProblem_ = rig.error().message;
    emit problemsChanged();
    return;
  }
  auto bound = face::BoundKnowledge::bind(face_.knowledge, *rig);
  if (!bound) {
    bindProblem_ = bound.error().message;
    emit problemsChanged();
    return;
  }
  bindProblem_.clear();
  face_.layout = std::move(mirrored);
  face_.rig = std::move(rig).value();
  face_.bound = std::move(bound).value();
  emit faceRebound();
  emit problemsChanged();
}

bool AvatarDocument::rebindInPlace(const face::LinearMuscleSpec& before, const face::LinearMuscleSpec& after) {
  // Only the muscle's own values changed (not its name, side, mirror or region): its field and
  // its partner's are bound again, the rest of the face stays bound.
  if (before.muscle.name != after.muscle.name || before.mirror != after.mirror || before.side != after.side ||
      before.region != after.region || !bindProblem_.empty())
    return false;
  face::MuscleLayout mirrored = layout_;
  face::mirrorPartners(mirrored);
  std::vector<std::string> names{after.muscle.name};
  if (!after.mirror.empty() && face_.rig.channel(after.mirror)) names.push_back(after.mirror);
  for (const std::string& name : names)
    if (!face_.rig.rebindLinear(mirrored, *avatar_, name)) return false;
  face_.layout = std::move(mirrored);
  emit faceRebound();
  emit problemsChanged();
  return true;
}

void AvatarDocument::replaceLinear(const std::string& name, const std::optional<face::LinearMuscleSpec>& spec,
                                   std::optional<std::size_t> index) {
  const auto at = linearIndex(name);
  const std::optional<face::LinearMuscleSpec> before = at ? std::optional(layout_.linear[*at]) : std::nullopt;
  if (at && spec) layout_.linear[*at] = *spec;
  else if (at) layout_.linear.erase(layout_.linear.begin() + std::ptrdiff_t(*at));
  else if (spec) layout_.linear.insert(layout_.linear.begin() + std::ptrdiff_t(std::min(index.value_or(layout_.linear.size()), layout_.linear.size())), *spec);
  if (!(before && spec && rebindInPlace(*before, *spec))) rebind();
  emit muscleChanged(QString::fromStdString(name));
  if (spec && spec->muscle.name != name) emit muscleChanged(QString::fromStdString(spec->muscle.name));
}

void AvatarDocument::replaceRegion(const std::string& name, const std::optional<face::NamedRegion>& region) {
  auto it = std::find_if(layout_.regions.begin(), layout_.regions.end(), [&](auto& r) { return r.name == name; });
  if (it != layout_.regions.end() && region) *it = *region;
  else if (it != layout_.regions.end()) layout_.regions.erase(it);
  else if (region) layout_.regions.push_back(*region);
  rebind();
  emit regionChanged(QString::fromStdString(name));
}

const face::RotatorSpec* AvatarDocument::findRotator(const std::string& name) const {
  for (const face::RotatorSpec& spec : layout_.rotators)
    if (spec.rotator.name == name) return &spec;
  return nullptr;
}

const face::SphincterSpec* AvatarDocument::findSphincter(const std::string& name) const {
  for (const face::SphincterSpec& spec : layout_.sphincters)
    if (spec.muscle.name == name) return &spec;
  return nullptr;
}

void AvatarDocument::replaceMarker(const std::string& name, const glm::vec3& position) {
  markers_[name] = position;
  rigStale_ = true;
  emit markersChanged();
}

const model::Landmark* AvatarDocument::findLandmark(const std::string& name) const {
  for (const model::Landmark& l : landmarks_)
    if (l.name == name) return &l;
  return nullptr;
}

void AvatarDocument::replaceLandmark(const model::Landmark& landmark) {
  for (model::Landmark& l : landmarks_)
    if (l.name == landmark.name) l = landmark;
  emit landmarksChanged();
}

Status AvatarDocument::refit() {
  if (!rig_) return errorAt(description_.string(), "has no <skeleton> to fit");
  const model::Part* body = nullptr;
  for (const model::Part& part : avatar_->parts)
    if (part.motion.rig) body = &part;
  AVATARA_TRY(biped, body::loadBipedTemplate(body->motion.bipedTemplate));
  const model::MeshInstance* mesh = avatar_->findMesh(rig_->mesh);
  AVATARA_TRY(fitted, body::buildRig(biped, rig_->mesh, mesh->mesh, &markers_));
  fitted.attachments = rig_->attachments;
  body::lockEyeSockets(fitted, mesh->mesh.positions, [&](const std::string& id) {
    return std::span<const glm::vec3>(avatar_->findMesh(id)->mesh.positions);
  });
  fitted.shells = rig_->shells;
  body::weightShells(fitted);
  rig_ = std::make_shared<const body::Rig>(std::move(fitted));
  rigStale_ = false;
  emit rigChanged();
  return success();
}

void AvatarDocument::replaceRotator(const std::string& name, const face::RotatorSpec& spec) {
  for (face::RotatorSpec& r : layout_.rotators)
    if (r.rotator.name == name) r = spec;
  rebind();
  emit muscleChanged(QString::fromStdString(name));
}

void AvatarDocument::replaceSphincter(const std::string& name, const face::SphincterSpec& spec) {
  for (face::SphincterSpec& s : layout_.sphincters)
    if (s.muscle.name == name) s = spec;
  rebind();
  emit muscleChanged(QString::fromStdString(name));
}

std::optional<std::size_t> AvatarDocument::expressionIndex(const std::string& name) const {
  const auto& all = face_.knowledge.expressions;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].name == name) return i;
  return std::nullopt;
}

void AvatarDocument::replaceExpression(const std::string& name, const std::optional<face::Expression>& expression,
                                       std::optional<std::size_t> index) {
  auto& all = face_.knowledge.expressions;
  const auto at = expressionIndex(name);
  if (at && expression) all[*at] = *expression;
  else if (at) all.erase(all.begin() + std::ptrdiff_t(*at));
  else if (expression) all.insert(all.begin() + std::ptrdiff_t(std::min(index.value_or(all.size()), all.size())), *expression);
  // Expressions written as this one at an intensity follow it; with it gone they keep their units.
  for (face::Expression& e : all) {
    if (e.base != name) continue;
    if (!expression) {
      e.base.clear();
      continue;
    }
    e.actionUnits.clear();
    for (auto [id, w] : expression->actionUnits) e.actionUnits[id] = w * e.baseIntensity;
  }
  rebindKnowledge();
  emit expressionChanged(QString::fromStdString(name));
}

void AvatarDocument::replaceExpressions(const std::vector<face::Expression>& expressions) {
  face_.knowledge.expressions = expressions;
  rebindKnowledge();
  emit expressionChanged({});
}

void AvatarDocument::replaceViseme(const face::Viseme& viseme) {
  for (face::Viseme& v : face_.knowledge.visemes)
    if (v.id == viseme.id) v = viseme;
  rebindKnowledge();
  emit visemeChanged(viseme.id);
}

void AvatarDocument::replaceVisemes(const std::vector<face::Viseme>& visemes) {
  face_.knowledge.visemes = visemes;
  rebindKnowledge();
  emit visemeChanged(0);
}

void AvatarDocument::rebindKnowledge() {
  auto bound = face::BoundKnowledge::bind(face_.knowledge, face_.rig);
  if (!bound) {
    bindProblem_ = bound.error().message;
  } else {
    bindProblem_.clear();
    face_.bound = std::move(bound).value();
  }
  emit faceRebound();
  emit problemsChanged();
}

void AvatarDocument::replaceLayout(const face::MuscleLayout& layout) {
  layout_ = layout;
  rebind();
  emit layoutChanged();
}

Status AvatarDocument::savable() const {
  for (const Problem& problem : problems())
    if (problem.blocksSaving) return errorAt(layoutPath_.string(), (problem.element.empty() ? "" : problem.element + ": ") + problem.message +
                                            " (fix it before saving)");
  return success();
}

Status AvatarDocument::save() {
  AVATARA_CHECK(savable());
  AVATARA_CHECK(writeFileAtomically(layoutPath_, face::mergeMuscleLayout(openedText_, openedLayout_, layout_)));
  // Landmarks moved since the last save; one moved back to where it was opened gets the
  // description's own text again.
  std::vector<model::LandmarkPoint> moved;
  for (std::size_t i = 0; i < landmarks_.size(); ++i) {
    if (landmarks_[i].position == savedLandmarks_[i].position) continue;
    std::string text = xml_text::vec3(landmarks_[i].position);
    for (const model::LandmarkPoint& opened : openedLandmarkPoints_)
      if (opened.name == landmarks_[i].name && landmarks_[i].position == openedLandmarks_[i].position) text = opened.text;
    moved.push_back({landmarks_[i].name, text});
  }
  if (!moved.empty()) {
    AVATARA_CHECK(model::writeLandmarkPoints(description_, moved));
    savedLandmarks_ = landmarks_;
  }
  if (rig_ && markers_ != savedMarkers_) {
    AVATARA_CHECK(model::writeSkeletonMarkers(description_, markers_));
    savedMarkers_ = markers_;
  }
  // The expressions file is written when it would change: edits since the last save, even
  // ones that returned the expressions to how they were opened.
  if (!sameExpressions(face_.knowledge.expressions, savedExpressions_)) {
    AVATARA_CHECK(writeFileAtomically(expressionsPath(), face::mergeExpressions(openedExpressionsText_, openedExpressions_,
                                                                                 face_.knowledge.expressions)));
    savedExpressions_ = face_.knowledge.expressions;
  }
  if (!sameVisemes(face_.knowledge.visemes, savedVisemes_)) {
    AVATARA_CHECK(writeFileAtomically(visemesPath(), face::mergeVisemes(openedVisemesText_, openedVisemes_, face_.knowledge.visemes)));
    savedVisemes_ = face_.knowledge.visemes;
  }
  undo_->setClean();
  discardRecovery();
  return success();
}

Status AvatarDocument::saveAs(const fs::path& description) {
  AVATARA_CHECK(savable());  // refused before anything is copied
  AVATARA_TRY(copy, model::copyDescription(description_, description, DataSearchPath::fromEnvironment()));
  // The files the copy owns now are the ones edits go to; shared ones stay shared.
  const auto moved = [&](const fs::path& file) {
    std::error_code error;
    const fs::path canonical = fs::weakly_canonical(file, error);
    for (const model::DescriptionCopy::File& f : copy.files)
      if (f.from == canonical) return f.to;
    return file;
  };
  discardRecovery();  // the edits are about to be saved, in the copy
  description_ = fs::absolute(description).lexically_normal();
  layoutPath_ = moved(layoutPath_);
  face_.knowledge.expressionFile = moved(face_.knowledge.expressionFile);
  face_.knowledge.visemeFile = moved(face_.knowledge.visemeFile);
  face_.knowledge.actionUnitFile = moved(face_.knowledge.actionUnitFile);
  face_.layout.file = layout_.file = layoutPath_;
  avatar_->description = description_;
  for (model::Part& part : avatar_->parts) {
    model::FaceFiles& files = part.motion.face;
    if (files.empty()) continue;
    files.muscles = moved(files.muscles);
    files.actionUnits = moved(files.actionUnits);
    files.expressions = moved(files.expressions);
    files.visemes = moved(files.visemes);
  }
  AVATARA_CHECK(save());
  emit pathsChanged();
  return success();
}

fs::path AvatarDocument::recoveryPath() const {
  return layoutPath_.parent_path() / (layoutPath_.filename().string() + ".recovery");
}

fs::path AvatarDocument::expressionsRecoveryPath() const {
  return expressionsPath().parent_path() / (expressionsPath().filename().string() + ".recovery");
}

bool AvatarDocument::sameExpressions(const std::vector<face::Expression>& a, const std::vector<face::Expression>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const face::Expression& x, const face::Expression& y) { return x.sameAs(y); });
}

fs::path AvatarDocument::descriptionRecoveryPath() const {
  return description_.parent_path() / (description_.filename().string() + ".recovery");
}

bool AvatarDocument::landmarksMoved(const std::vector<model::Landmark>& since) const {
  for (std::size_t i = 0; i < landmarks_.size() && i < since.size(); ++i)
    if (landmarks_[i].position != since[i].position) return true;
  return false;
}

fs::path AvatarDocument::visemesRecoveryPath() const {
  return visemesPath().parent_path() / (visemesPath().filename().string() + ".recovery");
}

bool AvatarDocument::sameVisemes(const std::vector<face::Viseme>& a, const std::vector<face::Viseme>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const face::Viseme& x, const face::Viseme& y) { return x.sameAs(y); });
}

bool AvatarDocument::expressionsChanged() const { return !sameExpressions(face_.knowledge.expressions, openedExpressions_); }

Status AvatarDocument::writeRecovery() const {
  AVATARA_CHECK(writeFileAtomically(recoveryPath(), face::mergeMuscleLayout(openedText_, openedLayout_, layout_)));
  if (expressionsChanged())
    AVATARA_CHECK(writeFileAtomically(expressionsRecoveryPath(), face::mergeExpressions(openedExpressionsText_, openedExpressions_,
                                                                                         face_.knowledge.expressions)));
  if (!sameVisemes(face_.knowledge.visemes, openedVisemes_))
    AVATARA_CHECK(writeFileAtomically(visemesRecoveryPath(), face::mergeVisemes(openedVisemesText_, openedVisemes_, face_.knowledge.visemes)));
  if ((rig_ && markers_ != savedMarkers_) || landmarksMoved(savedLandmarks_)) {
    // The description as saved, with the markers and landmarks as they are now, written to a
    // temporary name first so that a crash never leaves a half-edited recovery file.
    const fs::path recovery = descriptionRecoveryPath();
    const fs::path building = recovery.string() + ".part";
    AVATARA_TRY(saved, readFileBounded(description_, limits::kMaxDescriptionBytes, "an avatar description"));
    AVATARA_CHECK(writeFileAtomically(building, saved));
    if (rig_) AVATARA_CHECK(model::writeSkeletonMarkers(building, markers_));
    AVATARA_CHECK(model::writeLandmarks(building, landmarks_));
    std::error_code error;
    fs::rename(building, recovery, error);
    if (error) return errorAt(recovery.string(), "cannot be written: " + error.message());
  }
  return success();
}

AvatarDocument::Recovered AvatarDocument::pendingRecovery() const {
  Recovered found;
  std::error_code ec;
  if (fs::exists(recoveryPath(), ec))
    if (auto recovered = face::loadMuscleLayout(recoveryPath())) {
      face::MuscleLayout layout = std::move(recovered).value();
      layout.file = layout_.file;
      const bool same = layout.regions == layout_.regions && layout.linear == layout_.linear &&
                        layout.sphincters == layout_.sphincters && layout.rotators == layout_.rotators;
      if (!same) found.layout = std::move(layout);
    }
  if (fs::exists(expressionsRecoveryPath(), ec)) {
    const face::FaceKnowledge& k = face_.knowledge;
    if (auto recovered = face::loadFaceKnowledge(k.actionUnitFile, expressionsRecoveryPath(), k.visemeFile))
      if (!sameExpressions(recovered->expressions, k.expressions)) found.expressions = std::move(recovered->expressions);
  }
  if (fs::exists(visemesRecoveryPath(), ec)) {
    const face::FaceKnowledge& k = face_.knowledge;
    if (auto recovered = face::loadFaceKnowledge(k.actionUnitFile, k.expressionFile, visemesRecoveryPath()))
      if (!sameVisemes(recovered->visemes, k.visemes)) found.visemes = std::move(recovered->visemes);
  }
  if (fs::exists(descriptionRecoveryPath(), ec)) {
    const body::Markers markers = model::readSkeletonMarkers(descriptionRecoveryPath());
    if (rig_ && !markers.empty() && markers != markers_) found.markers = markers;
    std::vector<model::Landmark> landmarks = landmarks_;
    for (const model::LandmarkPoint& point : model::readLandmarkPoints(descriptionRecoveryPath())) {
      glm::vec3 p;
      if (std::sscanf(point.text.c_str(), "%f %f %f", &p.x, &p.y, &p.z) != 3) continue;
      for (model::Landmark& l : landmarks) {
        if (l.name != point.name) continue;
        l.position = p;
        // A landmark snapped to a mesh was written at its vertex: find that vertex again.
        if (const model::MeshInstance* mesh = l.vertex ? avatar_->findMesh(l.mesh) : nullptr) {
          float best = std::numeric_limits<float>::max();
          for (std::uint32_t v = 0; v < mesh->mesh.positions.size(); ++v)
            if (const float d = glm::distance(mesh->mesh.positions[v], p); d < best) best = d, l.vertex = v;
        }
      }
    }
    if (landmarksMoved(landmarks)) found.landmarks = std::move(landmarks);
  }
  return found;
}

void AvatarDocument::discardRecovery() const {
  std::error_code ec;
  fs::remove(recoveryPath(), ec);
  fs::remove(expressionsRecoveryPath(), ec);
  fs::remove(visemesRecoveryPath(), ec);
  fs::remove(descriptionRecoveryPath(), ec);
}

}  // namespace avatara::editor
