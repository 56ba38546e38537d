#include "editor/viewport/viewport.h"

#include <algorithm>
#include <cmath>

#include <QApplication>
#include <QMouseEvent>
#include <QPainter>
#include <QTimer>
#include <QWheelEvent>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "editor/tools/tool_manager.h"
#include "editor/viewport/muscle_gizmo.h"
#include "plugins/openmesh/levels_of_detail.h"
#include "render/camera.h"
#include "render/offscreen_renderer.h"
#include "runtime/body/rig.h"
#include "runtime/face/face_rig.h"

namespace avatara::editor {

namespace {

// Influence: blue where a muscle barely moves the skin, through green and yellow to red where
// it moves it most; transparent where it does not reach.
glm::vec4 heat(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  const glm::vec3 stops[] = {{0.15f, 0.3f, 1.0f}, {0.1f, 0.9f, 0.4f}, {1.0f, 0.9f, 0.1f}, {1.0f, 0.15f, 0.1f}};
  const float x = t * 3.0f;
  const int i = std::min(int(x), 2);
  const glm::vec3 c = glm::mix(stops[i], stops[i + 1], x - float(i));
  return {c, 0.35f + 0.55f * std::sqrt(t)};
}

}  // namespace

// How long the scene must be still before its antialiased frame is drawn: longer than the
// gap between two steps of a drag or a slider, short enough not to be waited for.
constexpr int kSettleMilliseconds = 180;

// The view's background: darker than the command line's studio grey, so panels and the
// picture do not blur into one.
constexpr glm::vec3 kBackground{0.16f, 0.17f, 0.19f};

Viewport::Viewport(ToolContext context, ToolManager* tools, QWidget* parent)
    : QWidget(parent), context_(context), tools_(tools), settle_(new QTimer(this)) {
  context_.viewport = this;
  setAttribute(Qt::WA_OpaquePaintEvent);  // every pixel is painted: no background first
  settle_->setSingleShot(true);
  settle_->setInterval(kSettleMilliseconds);
  connect(settle_, &QTimer::timeout, this, [this] {
    if (settled_) return;
    sceneDirty_ = true;
    update();
  });
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
  connect(context_.state, &EditorState::previewChanged, this, &Viewport::refreshPose);
  connect(context_.state, &EditorState::overlayChanged, this, [this] {
    overlayDirty_ = true;
    sceneChanged();
  });
  connect(context_.state, &EditorState::selectionChanged, this, [this] {
    overlayDirty_ = true;
    sceneChanged();
  });
  connect(tools_, &ToolManager::currentChanged, this, [this](Tool* previous, Tool* current) {
    if (previous) previous->deactivate(context_);
    if (current) {
      current->activate(context_);
      setCursor(current->cursor());
    }
    overlayDirty_ = true;
    sceneChanged();
  });
  if (tools_->current()) setCursor(tools_->current()->cursor());
}

Viewport::~Viewport() = default;

void Viewport::sceneChanged() {
  sceneDirty_ = true;
  update();
}

void Viewport::setDocument(AvatarDocument* document) {
  if (context_.document) disconnect(context_.document, nullptr, this, nullptr);
  context_.document = document;
  needsUpload_ = true;
  levels_.clear();
  shownLevel_ = 0;
  if (document) {
    frame_ = model::restFrame(document->avatar());
    const geometry::Mesh& face = document->avatar().meshAt(document->faceMesh())->mesh;
    bvh_.build(face.positions, face.triangles);
    connect(document, &AvatarDocument::faceRebound, this, [this] {
      overlayDirty_ = true;
      refreshPose();
    });
    connect(document, &AvatarDocument::markersChanged, this, qOverload<>(&Viewport::update));
    connect(document, &AvatarDocument::landmarksChanged, this, qOverload<>(&Viewport::update));
    connect(document, &AvatarDocument::rigChanged, this, [this] {
      overlayDirty_ = true;
      // The levels carry the old skin weights: made again when next drawn.
      levels_.clear();
      if (shownLevel_ != 0) needsUpload_ = true, shownLevel_ = 0;
      sceneChanged();
    });
    setPreset(ViewPreset::Face);
    refreshPose();
  }
  sceneChanged();
}

void Viewport::setCamera(const OrbitCamera& camera) {
  camera_ = camera;
  sceneChanged();
}

float Viewport::aspect() const { return height() > 0 ? float(width()) / float(height()) : 1.0f; }

void Viewport::setPreset(ViewPreset preset) {
  if (!context_.document) return;
  const model::Avatar& avatar = context_.document->avatar();
  switch (preset) {
    case ViewPreset::Face: camera_ = OrbitCamera::from(render::frameAvatar(avatar, render::CameraPreset::Face, aspect())); break;
    case ViewPreset::Bust: camera_ = OrbitCamera::from(render::frameAvatar(avatar, render::CameraPreset::Bust, aspect())); break;
    case ViewPreset::Body: camera_ = OrbitCamera::from(render::frameAvatar(avatar, render::CameraPreset::Body, aspect())); break;
    case ViewPreset::Left:
      camera_ = OrbitCamera::from(render::frameAvatar(avatar, render::CameraPreset::Face, aspect()));
      camera_.orbit(90.0f, 0.0f);
      break;
    case ViewPreset::Right:
      camera_ = OrbitCamera::from(render::frameAvatar(avatar, render::CameraPreset::Face, aspect()));
      camera_.orbit(-90.0f, 0.0f);
      break;
  }
  sceneChanged();
}

void Viewport::frameSelected() {
  if (!context_.document) return;
  const face::LinearMuscleSpec* muscle = nullptr;
  for (const auto& spec : context_.document->boundLinear())
    if (spec.muscle.name == context_.state->selectedMuscle()) muscle = &spec;
  if (!muscle) {
    setPreset(ViewPreset::Face);
    return;
  }
  camera_.target = 0.5f * (muscle->muscle.attachment + muscle->muscle.insertion);
  const float reach = std::max(muscle->muscle.outerRadius, 0.01f) * 1.1f;
  camera_.distance = reach / std::tan(0.5f * camera_.verticalFovDegrees * 3.14159265f / 180.0f);
  sceneChanged();
}

void Viewport::setWireframe(bool on) {
  wireframe_ = on;
  sceneChanged();
}

void Viewport::refreshPose() {
  AvatarDocument* document = context_.document;
  if (!document) return;
  const face::FacePose pose = context_.state->pose(*document);
  face::evaluate(document->avatar(), document->face().rig, pose, frame_);
  performing_ = false;
  bvh_.refit(frame_.meshes[document->faceMesh()].positions);
  frameDirty_ = true;
  sceneChanged();
}

void Viewport::showFrame(const model::AvatarFrame& frame) {
  AvatarDocument* document = context_.document;
  if (!document || frame.meshes.size() != frame_.meshes.size()) return;
  frame_ = frame;
  performing_ = true;
  bvh_.refit(frame_.meshes[document->faceMesh()].positions);
  frameDirty_ = true;
  sceneChanged();
}

void Viewport::updateOverlay() {
  overlayDirty_ = false;
  AvatarDocument* document = context_.document;
  const std::size_t mesh = document->faceMesh();
  const std::string& joint = context_.state->selectedJoint();
  const body::Rig* body = document->rig();
  if (tools_->current() && tools_->current()->id() == QLatin1String("marker") && body && !joint.empty()) {
    // The joint's skin weights on the mesh it skins, as a heat map.
    const auto skinned = document->avatar().meshIndex(body->mesh);
    const auto index = body->skeleton.find(joint);
    if (skinned && index) {
      if (*skinned != mesh) setOverlay(mesh, {});
      std::vector<glm::vec4> colours(body->weights.vertexCount, glm::vec4(0.0f));
      for (std::uint32_t v = 0; v < body->weights.vertexCount; ++v)
        for (const body::Influence& influence : body->weights.of(v))
          if (influence.joint == *index && influence.weight > 0.01f) colours[v] = heat(influence.weight);
      setOverlay(*skinned, colours);
      return;
    }
  }
  const std::string& region = context_.state->selectedRegion();
  const bool regionTool = tools_->current() && (tools_->current()->id() == QLatin1String("brush") ||
                                                tools_->current()->id() == QLatin1String("shape"));
  if (regionTool && !region.empty()) {
    // Painting: the region's weights, as the runtime selects them on the rest mesh.
    const geometry::Mesh& rest = document->avatar().meshAt(mesh)->mesh;
    std::vector<glm::vec4> colours(rest.positions.size(), glm::vec4(0.0f));
    if (const face::NamedRegion* named = document->layout().findRegion(region)) {
      const model::Region selected = model::selectRegion(named->definition, rest.positions, rest.normals);
      for (std::size_t i = 0; i < selected.vertices.size(); ++i)
        colours[selected.vertices[i]] = glm::vec4(0.75f, 0.2f, 0.9f, 0.25f + 0.65f * selected.weights[i]);
    }
    setOverlay(mesh, colours);
    return;
  }
  const std::string& selected = context_.state->selectedMuscle();
  if (!context_.state->influenceOverlay() || selected.empty()) {
    setOverlay(mesh, {});
    return;
  }
  // How far each vertex moves at full contraction of the muscle and its mirrored partner.
  const face::FaceRig& rig = document->face().rig;
  std::vector<float> reach(frame_.meshes[mesh].positions.size(), 0.0f);
  std::vector<std::string> names{selected};
  if (auto owner = document->ownerOf(selected)) {
    names.push_back(owner->name);
    if (const auto* spec = document->findLinear(owner->name)) names.push_back(spec->mirror);
  }
  for (const std::string& name : names) {
    const auto channel = rig.channel(name);
    const face::BoundField* field = channel ? rig.field(*channel) : nullptr;
    if (!field) continue;
    for (std::size_t i = 0; i < field->vertices.size(); ++i)
      reach[field->vertices[i]] = std::max(reach[field->vertices[i]], glm::length(field->full[i]));
  }
  const float most = *std::max_element(reach.begin(), reach.end());
  std::vector<glm::vec4> colours(reach.size(), glm::vec4(0.0f));
  if (most > 0.0f)
    for (std::size_t v = 0; v < reach.size(); ++v)
      if (reach[v] > most * 0.01f) colours[v] = heat(reach[v] / most);
  setOverlay(mesh, colours);
}

void Viewport::setOverlay(std::size_t mesh, const std::vector<glm::vec4>& colours) {
  if (shownLevel_ == 0 || colours.empty() || mesh >= levelMaps_[shownLevel_].vertexOf.size() ||
      levelMaps_[shownLevel_].vertexOf[mesh].empty()) {
    renderer_->setOverlay(mesh, colours);
    return;
  }
  const auto& vertexOf = levelMaps_[shownLevel_].vertexOf[mesh];
  std::vector<glm::vec4> gathered(vertexOf.size());
  for (std::size_t v = 0; v < vertexOf.size(); ++v) gathered[v] = vertexOf[v] < colours.size() ? colours[vertexOf[v]] : glm::vec4(0.0f);
  renderer_->setOverlay(mesh, gathered);
}

void Viewport::setLevelOfDetail(int level) {
  requestedLevel_ = std::clamp(level, kAutomaticLevel, int(model::kLevelShares.size()) - 1);
  sceneChanged();
}

std::size_t Viewport::levelToDraw() {
  const model::Avatar& avatar = context_.document->avatar();
  const std::size_t wanted =
      requestedLevel_ >= 0 ? std::size_t(requestedLevel_)
                           : levelSelector_.select(render::projectedHeight(camera_.camera(), avatar.bounds(), aspect(),
                                                                           int(std::lround(height() * devicePixelRatioF()))));
  if (wanted != 0 && levels_.empty()) {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    auto made = plugins::makeLevels(avatar);
    QApplication::restoreOverrideCursor();
    if (!made) {
      qWarning("avatara-editor: %s", made.error().message.c_str());
      requestedLevel_ = 0;
      return 0;
    }
    levels_ = std::move(made).value();
    levelMaps_.clear();
    for (const model::Avatar& level : levels_) levelMaps_.push_back(model::mapLevel(avatar, level));
  }
  return wanted;
}

std::optional<geometry::SurfaceHit> Viewport::pick(const QPointF& point) const {
  if (!context_.document) return std::nullopt;
  return bvh_.intersect(rayAt(point), frame_.meshes[context_.document->faceMesh()].positions);
}

geometry::Ray Viewport::rayAt(const QPointF& point) const {
  const render::Camera c = camera_.camera();
  const glm::mat4 inverse = glm::inverse(c.projection(aspect()) * c.view());
  const float x = float(2.0 * point.x() / std::max(1, width()) - 1.0);
  const float y = float(1.0 - 2.0 * point.y() / std::max(1, height()));
  glm::vec4 nearPoint = inverse * glm::vec4(x, y, -1.0f, 1.0f), farPoint = inverse * glm::vec4(x, y, 1.0f, 1.0f);
  nearPoint /= nearPoint.w;
  farPoint /= farPoint.w;
  return {glm::vec3(nearPoint), glm::normalize(glm::vec3(farPoint - nearPoint))};
}

std::optional<QPointF> Viewport::project(const glm::vec3& p) const {
  const render::Camera c = camera_.camera();
  const glm::vec4 clip = c.projection(aspect()) * c.view() * glm::vec4(p, 1.0f);
  if (clip.w <= 1e-6f) return std::nullopt;
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return QPointF((ndc.x + 1.0) * 0.5 * width(), (1.0 - ndc.y) * 0.5 * height());
}

glm::vec3 Viewport::onViewPlane(const QPointF& point, const glm::vec3& anchor) const {
  const geometry::Ray ray = rayAt(point);
  const glm::vec3 normal = glm::normalize(camera_.target - camera_.eye());
  const float denominator = glm::dot(ray.direction, normal);
  if (std::abs(denominator) < 1e-6f) return anchor;
  return ray.origin + ray.direction * (glm::dot(anchor - ray.origin, normal) / denominator);
}

float Viewport::pixelsPerUnit(const glm::vec3& at) const {
  const auto a = project(at), b = project(at + camera_.right() * 0.01f);
  if (!a || !b) return 0.0f;
  return float(std::hypot(b->x() - a->x(), b->y() - a->y()) / 0.01);
}

bool Viewport::prepareRenderer() {
  const qreal ratio = devicePixelRatioF();
  const int width = std::max(1, int(std::lround(this->width() * ratio)));
  const int height = std::max(1, int(std::lround(this->height() * ratio)));
  if (!renderer_) {
    if (!renderError_.empty()) return false;
    // 4× multisampling for the still picture, as the command line draws; AVATARA_EDITOR_SAMPLES
    // sets another count (0: never antialiased).
    bool given = false;
    const int samples = qEnvironmentVariableIntValue("AVATARA_EDITOR_SAMPLES", &given);
    auto made = render::OffscreenRenderer::create({width, height, given ? std::clamp(samples, 0, 16) : 4});
    if (!made) {
      renderError_ = made.error().message;
      qWarning("avatara-editor: %s", renderError_.c_str());
      return false;
    }
    renderer_ = std::move(made).value();
  } else if (Status resized = renderer_->resize(width, height); !resized) {
    renderError_ = resized.error().message;
    renderer_.reset();
    return false;
  }
  if (context_.document) {
    const std::size_t level = levelToDraw();
    if (level != shownLevel_) {
      shownLevel_ = level;
      needsUpload_ = true;
      if (level != 0) levelFrame_ = model::restFrame(levels_[level]);
    }
  }
  if (needsUpload_) {
    needsUpload_ = false;
    if (context_.document) {
      const model::Avatar& drawn = shownLevel_ == 0 ? context_.document->avatar() : levels_[shownLevel_];
      emit levelShown(int(shownLevel_), qulonglong(drawn.triangleCount()));
      if (Status status = renderer_->load(drawn); !status) {
        renderError_ = status.error().message;
        renderer_.reset();
        return false;
      }
      frameDirty_ = overlayDirty_ = true;
    }
  }
  return true;
}

bool Viewport::renderScene(bool antialias) {
  if (!context_.document || !prepareRenderer()) return false;
  if (frameDirty_) {
    if (shownLevel_ == 0) {
      renderer_->upload(frame_);
    } else {
      model::gatherFrame(levelMaps_[shownLevel_], frame_, levelFrame_);
      renderer_->upload(levelFrame_);
    }
    frameDirty_ = false;
  }
  if (overlayDirty_) updateOverlay();
  render::DrawOptions draw;
  draw.antialias = antialias ? render::DrawOptions::Antialias::Multisample : render::DrawOptions::Antialias::None;
  draw.background = kBackground;
  if (wireframe_) draw.wireframe = glm::vec4(0.05f, 0.05f, 0.08f, 0.35f);
  if (Status drawn = renderer_->drawUploaded(camera_.camera(), draw); !drawn) {
    renderError_ = drawn.error().message;
    return false;
  }
  framesDrawn_ += 1;
  return true;
}

void Viewport::drawFrame(bool antialias) {
  if (renderScene(antialias)) renderer_->finish();
}

std::string Viewport::rendererName() const { return renderer_ ? renderer_->glRenderer() : renderError_; }

void Viewport::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  const qreal ratio = devicePixelRatioF();
  const QSize pixels(std::max(1, int(std::lround(width() * ratio))), std::max(1, int(std::lround(height() * ratio))));
  if (!context_.document) {
    painter.fillRect(rect(), QColor::fromRgbF(kBackground.r, kBackground.g, kBackground.b));
    return;
  }
  if (sceneDirty_ || picture_.size() != pixels) {
    // A change is drawn at once without multisampling; the antialiased picture follows when
    // the scene has been still (the settle timer), unless there is nothing to gain.
    const bool antialias = !settle_->isActive() && sceneDirty_ && !settled_ && picture_.size() == pixels;
    sceneDirty_ = false;
    if (renderScene(antialias)) {
      if (picture_.size() != pixels) picture_ = QImage(pixels, QImage::Format_RGB32);
      picture_.setDevicePixelRatio(ratio);
      renderer_->readArgb32(picture_.bits(), std::size_t(picture_.bytesPerLine()));
      settled_ = antialias || renderer_->options().samples == 0;
      if (!settled_) settle_->start();
    }
  }
  if (!renderError_.empty() && !renderer_) {
    painter.fillRect(rect(), QColor::fromRgbF(kBackground.r, kBackground.g, kBackground.b));
    painter.setPen(Qt::white);
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                     tr("The view cannot be drawn: %1").arg(QString::fromStdString(renderError_)));
    return;
  }
  painter.drawImage(QPointF(0, 0), picture_);
  if (performing_) return;  // a performance is watched, not edited
  paintGizmos(painter);
  if (Tool* tool = tools_->current()) tool->paint(context_, painter);
}

void Viewport::paintGizmos(QPainter& painter) {
  // Muscles are drawn while muscles are being worked on; the other tools draw their own.
  const QString tool = tools_->current() ? tools_->current()->id() : QString();
  if (tool != QLatin1String("select") && tool != QLatin1String("muscle")) return;
  const std::string& selected = context_.state->selectedMuscle();
  const auto owner = context_.document->ownerOf(selected);
  for (const face::LinearMuscleSpec& spec : context_.document->boundLinear()) {
    const bool isSelected = spec.muscle.name == selected;
    // The partner of the selection moves with it: drawn as its mirror.
    const bool partner = !isSelected && owner &&
                         (spec.muscle.name == owner->name ||
                          (context_.document->findLinear(owner->name) && context_.document->findLinear(owner->name)->mirror == spec.muscle.name));
    paintMuscleGizmo(painter, *this, spec.muscle,
                     isSelected ? GizmoStyle::Selected : partner ? GizmoStyle::Mirrored : GizmoStyle::Plain);
  }
}

void Viewport::mousePressEvent(QMouseEvent* event) {
  last_ = event->position();
  if (event->button() == Qt::MiddleButton) {
    drag_ = Drag::Pan;
    return;
  }
  if (event->button() == Qt::RightButton || (event->modifiers() & Qt::AltModifier)) {
    drag_ = Drag::Orbit;
    return;
  }
  if (Tool* tool = tools_->current(); tool && context_.document && tool->mousePressed(context_, event)) {
    drag_ = Drag::Tool;
    update();
    return;
  }
  drag_ = Drag::Orbit;  // an empty drag turns the view
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
  const QPointF delta = event->position() - last_;
  last_ = event->position();
  switch (drag_) {
    case Drag::Orbit:
      camera_.orbit(float(-delta.x()) * 0.4f, float(delta.y()) * 0.4f);
      sceneChanged();
      return;
    case Drag::Pan: {
      const float perPixel = 1.0f / std::max(pixelsPerUnit(camera_.target), 1e-3f);
      camera_.pan(float(-delta.x()) * perPixel, float(delta.y()) * perPixel);
      sceneChanged();
      return;
    }
    case Drag::Tool:
    case Drag::None:
      break;
  }
  if (Tool* tool = tools_->current(); tool && context_.document && tool->mouseMoved(context_, event)) update();
  if (drag_ == Drag::None && context_.document) {
    if (const auto hit = pick(event->position()))
      emit hovered(QStringLiteral("vertex %1   (%2, %3, %4)")
                       .arg(hit->vertex)
                       .arg(double(hit->point.x), 0, 'f', 4)
                       .arg(double(hit->point.y), 0, 'f', 4)
                       .arg(double(hit->point.z), 0, 'f', 4));
  }
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
  if (drag_ == Drag::Tool)
    if (Tool* tool = tools_->current(); tool && context_.document) tool->mouseReleased(context_, event);
  drag_ = Drag::None;
  update();
}

void Viewport::wheelEvent(QWheelEvent* event) {
  camera_.zoom(std::pow(1.0015f, float(event->angleDelta().y())));
  sceneChanged();
}

}  // namespace avatara::editor
