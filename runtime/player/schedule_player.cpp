#include "runtime/player/schedule_player.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/gtc/quaternion.hpp>

#include "runtime/body/rig.h"
#include "runtime/core/angles.h"
#include "runtime/core/easing.h"
#include "runtime/face/face_model.h"

namespace avatara::player {

SchedulePlayer::SchedulePlayer(pipeline::Schedule schedule, const face::FaceModel* face, const body::Rig* rig)
    : schedule_(std::move(schedule)), face_(face), rig_(rig) {
  track_ = speech::trackOf(schedule_.visemes, schedule_.duration);
  if (face_) {
    blend_.emplace(face_->rig, face_->bound);
    visemeIndex_.resize(speech::kNeutralViseme + 1);
    for (int v = 1; v <= speech::kNeutralViseme; ++v) visemeIndex_[std::size_t(v)] = face_->bound.viseme(v);
    for (const auto& e : schedule_.expressions) {
      expressionIndex_.push_back(face_->bound.expression(e.name));
      expressionUnits_.push_back(expressionIndex_.back() ? std::vector<std::size_t>{} : actionUnitsOf(e.name));
    }
    blinkUnit_ = face_->bound.actionUnit(45);
    innerBrow_ = face_->bound.actionUnit(1), outerBrow_ = face_->bound.actionUnit(2);
    for (std::size_t c = 0; c < face_->rig.channelCount(); ++c)
      if (face_->rig.channelKind(c) == face::ChannelKind::Eyelid) eyelids_.push_back(c);
  }
  for (const auto& h : schedule_.head) headShape_.push_back(pipeline::headShape(h.kind));
  for (const auto& g : schedule_.gaze) gazeDirection_.push_back(gazeTarget(g.kind));
  if (rig_) {
    if (auto h = rig_->skeleton.find("head")) head_ = int(*h);
    if (auto n = rig_->skeleton.find("neck")) neck_ = int(*n);
    auto index = [&](const char* name) { auto j = rig_->skeleton.find(name); return j ? int(*j) : -1; };
    spine_ = index("spine_01"), chest_ = index("spine_03");
    claviclesLeft_ = index("clavicle_left"), claviclesRight_ = index("clavicle_right");
    rest_ = body::restPose(rig_->skeleton);
    pose_ = rest_;
  }
}

void SchedulePlayer::facePose(double t, face::FacePose& pose) const {
  if (!face_) {
    pose.values.clear();
    return;
  }
  face::FaceBlend& blend = *blend_;
  blend.clear();
  if (!schedule_.visemes.empty()) {
    track_.weightsAt(t - schedule_.audioOffset, visemeWeights_);
    for (std::size_t v = 1; v < visemeWeights_.size(); ++v)
      if (visemeWeights_[v] > 0.0f && visemeIndex_[v]) blend.addViseme(*visemeIndex_[v], visemeWeights_[v]);
  }
  for (std::size_t i = 0; i < schedule_.expressions.size(); ++i) {
    if (!expressionIndex_[i] && expressionUnits_[i].empty()) continue;
    const float w = schedule_.expressions[i].weightAt(t);
    if (w <= 0.0f) continue;
    if (expressionIndex_[i]) blend.addExpression(*expressionIndex_[i], w);
    for (std::size_t unit : expressionUnits_[i]) blend.addActionUnit(unit, w);
  }
  if (blinkUnit_ && !blinks_.empty()) {
    // The last blink starting before t is the only one that can be under way (they never overlap).
    auto it = std::upper_bound(blinks_.begin(), blinks_.end(), t, [](double time, const Blink& b) { return time < b.start; });
    if (it != blinks_.begin())
      if (const float w = std::prev(it)->weightAt(t); w > 0.0f) blend.addActionUnit(*blinkUnit_, w);
  }
  if (const float brow = life_.browAt(t); brow > 0.0f) {
    if (innerBrow_) blend.addActionUnit(*innerBrow_, brow);
    if (outerBrow_) blend.addActionUnit(*outerBrow_, 0.7f * brow);
  }
  // The upper lids follow the eyes up and down (a lid that stays up as the eyes look down reads
  // as a stare): nearly one to one downward, half as far upward, where the lid soon stops.
  if (!eyelids_.empty()) {
    const float pitch = gazeAt(t).pitch;
    const float lid = pitch < 0.0f ? -0.9f * pitch : -0.5f * pitch;
    for (std::size_t c : eyelids_) blend.addChannel(c, lid);
  }
  blend.pose(pose);
}

std::vector<std::size_t> SchedulePlayer::actionUnitsOf(std::string_view name) const {
  // "au1+au2": FACS action units by number, as BML's face lexemes are realised.
  std::vector<std::size_t> units;
  while (name.size() > 2 && name.substr(0, 2) == "au") {
    name.remove_prefix(2);
    int id = 0;
    std::size_t digits = 0;
    while (digits < name.size() && std::isdigit(static_cast<unsigned char>(name[digits]))) id = id * 10 + (name[digits++] - '0');
    if (digits == 0) return {};
    if (auto unit = face_->bound.actionUnit(id)) units.push_back(*unit);
    name.remove_prefix(digits);
    if (!name.empty() && name.front() == '+') name.remove_prefix(1);
  }
  return name.empty() ? units : std::vector<std::size_t>{};
}

void SchedulePlayer::setBlinks(std::vector<Blink> blinks) { blinks_ = std::move(blinks); }

void SchedulePlayer::setLife(Life life) { life_ = std::move(life); }

face::FacePose SchedulePlayer::facePose(double t) const {
  face::FacePose pose;
  facePose(t, pose);
  return pose;
}

std::optional<Gaze> SchedulePlayer::gazeTarget(const std::string& name) {
  auto direction = pipeline::gazeDirectionOf(name);
  if (!direction) return std::nullopt;
  return Gaze{direction->yaw, direction->pitch};
}

Gaze SchedulePlayer::gazeAt(double t) const {
  // Each gaze holds from its start to its end, the eyes moving there and back in 0.15 s (a
  // saccade with its settling).
  constexpr double kMove = 0.15;
  Gaze g;
  for (std::size_t i = 0; i < schedule_.gaze.size(); ++i) {
    const auto& s = schedule_.gaze[i];
    if (t < s.start || t > s.end + kMove || !gazeDirection_[i]) continue;
    const double in = (t - s.start) / kMove, out = (s.end + kMove - t) / kMove;
    const float e = float(smoothstep(std::min(in, out)));
    g.yaw = glm::mix(g.yaw, s.intensity * gazeDirection_[i]->yaw, e);
    g.pitch = glm::mix(g.pitch, s.intensity * gazeDirection_[i]->pitch, e);
  }
  float yaw, pitch;
  life_.gazeAt(t, yaw, pitch);
  // Within what eyes turn to before the head must follow.
  g.yaw = std::clamp(g.yaw + yaw, -0.6f, 0.6f);
  g.pitch = std::clamp(g.pitch + pitch, -0.5f, 0.4f);
  return g;
}

void SchedulePlayer::setBodyMotion(body::Clip motion, const body::Skeleton& skeleton, double lead) {
  body_ = std::move(motion);
  lead_ = lead;
  bodyJoint_.assign(rig_ ? rig_->skeleton.size() : 0, -1);
  bodyOffset_.clear();
  for (const auto& j : skeleton.joints) bodyOffset_.push_back(j.offset);
  for (std::size_t j = 0; j < bodyJoint_.size(); ++j)
    if (auto found = skeleton.find(rig_->skeleton.joints[j].name)) bodyJoint_[j] = int(*found);
  motion_.resize(body_.jointCount);
}

void SchedulePlayer::jointsAt(double t, std::vector<glm::mat4>& joints) const {
  if (!rig_) {
    joints.clear();
    return;
  }
  std::copy(rest_.begin(), rest_.end(), pose_.begin());
  if (body_.frameCount() > 0) {
    body_.sample(float(t + lead_), motion_);
    for (std::size_t j = 0; j < pose_.size(); ++j) {
      const int k = bodyJoint_[j];
      if (k < 0) continue;
      pose_[j].rotation = motion_[std::size_t(k)].rotation;
      // Roots carry the motion's displacement from its own rest position.
      if (rig_->skeleton.joints[j].parent < 0)
        pose_[j].translation += motion_[std::size_t(k)].translation - bodyOffset_[std::size_t(k)];
    }
  }
  // A nod is two dips of the head, a shake three turns, easing in and out over the movement; a
  // tilt, turn or look up or down eases into its angle, holds, and eases back.
  for (std::size_t i = 0; i < schedule_.head.size(); ++i) {
    const auto& h = schedule_.head[i];
    if (t < h.start || t > h.end || head_ < 0 || !headShape_[i]) continue;
    const pipeline::HeadShape& shape = *headShape_[i];
    const double length = std::max(h.end - h.start, 1e-3), u = (t - h.start) / length;
    glm::quat turn;
    if (shape.oscillation != pipeline::HeadShape::Oscillation::None) {
      const bool shake = shape.oscillation == pipeline::HeadShape::Oscillation::Shake;
      const int swings = h.repetitions > 0 ? h.repetitions : shake ? 3 : 2;
      const float ease = float(std::sin(kPi * u));
      const float angle = h.intensity * (shake ? 0.16f : 0.14f) * ease * float(std::sin(kPi * u * swings));
      turn = glm::angleAxis(shake ? angle : std::abs(angle), shake ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
    } else {
      const double ramp = std::min(0.25, length / 3.0);
      const float e = h.intensity * float(smoothstep(std::min({1.0, (t - h.start) / ramp, (h.end - t) / ramp})));
      turn = glm::angleAxis(e * shape.yaw, glm::vec3(0, 1, 0)) * glm::angleAxis(e * shape.pitch, glm::vec3(1, 0, 0)) *
             glm::angleAxis(e * shape.roll, glm::vec3(0, 0, 1));
    }
    pose_[std::size_t(head_)].rotation = turn * pose_[std::size_t(head_)].rotation;
    if (neck_ >= 0) pose_[std::size_t(neck_)].rotation = glm::slerp(glm::quat(1, 0, 0, 0), turn, 0.4f) * pose_[std::size_t(neck_)].rotation;
  }
  if (!life_.empty()) addLife(t);
  joints.resize(rig_->skeleton.size());
  body::poseBody(rig_->skeleton, rig_->shoulders, pose_, joints);
}

void SchedulePlayer::addLife(double t) const {
  auto turn = [&](int joint, const glm::quat& q) {
    if (joint >= 0) pose_[std::size_t(joint)].rotation = q * pose_[std::size_t(joint)].rotation;
  };
  const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  float pitch, yaw, roll;
  life_.headAt(t, pitch, yaw, roll);
  const glm::quat head = glm::angleAxis(yaw, y) * glm::angleAxis(pitch, x) * glm::angleAxis(roll, z);
  turn(head_, head);
  turn(neck_, glm::slerp(glm::quat(1, 0, 0, 0), head, 0.3f));
  // Breathing lifts the chest and the shoulders; the neck takes the chest's tilt back so the
  // head stays where it looks.
  const float breath = life_.breathAt(t);
  const float lift = 0.6f * breath * kDegree, shrug = 1.2f * breath * kDegree;
  turn(chest_, glm::angleAxis(-lift, x));
  turn(neck_, glm::angleAxis(lift, x));
  turn(claviclesLeft_, glm::angleAxis(shrug, z));
  turn(claviclesRight_, glm::angleAxis(-shrug, z));
  life_.swayAt(t, roll, yaw);
  turn(spine_, glm::angleAxis(yaw, y) * glm::angleAxis(roll, z));
}

}  // namespace avatara::player
