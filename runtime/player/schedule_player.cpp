#include "runtime/player/schedule_player.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/gtc/quaternion.hpp>

#include "runtime/body/rig.h"
#include "runtime/face/face_knowledge.h"
#include "runtime/face/face_model.h"

namespace avatara::player {

SchedulePlayer::SchedulePlayer(pipeline::Schedule schedule, const face::FaceModel& face, const body::Rig* rig)
    : schedule_(std::move(schedule)), face_(face), rig_(rig) {
  track_ = speech::trackOf(schedule_.visemes, schedule_.duration);
  if (rig_) {
    if (auto h = rig_->skeleton.find("head")) head_ = int(*h);
    if (auto n = rig_->skeleton.find("neck")) neck_ = int(*n);
  }
}

face::FacePose SchedulePlayer::facePose(double t) const {
  face::FaceBlend blend(face_.rig, face_.knowledge);
  if (!schedule_.visemes.empty())
    for (const auto& [viseme, weight] : track_.weightsAt(t - schedule_.audioOffset))
      if (const face::Viseme* v = face_.knowledge.findViseme(viseme)) blend.addViseme(*v, weight);
  for (const auto& e : schedule_.expressions) {
    const float w = e.weightAt(t);
    if (w <= 0.0f) continue;
    if (const face::Expression* expression = face_.knowledge.findExpression(e.name)) blend.addExpression(*expression, w);
  }
  return blend.pose();
}

std::optional<SchedulePlayer::Gaze> SchedulePlayer::gazeTarget(const std::string& name) {
  // Eyes turn up to about 30° before the head would follow; these stay well inside.
  static const std::map<std::string, Gaze> targets = {
      {"addressee", {0.0f, 0.0f}}, {"listener", {0.0f, 0.0f}}, {"camera", {0.0f, 0.0f}}, {"front", {0.0f, 0.0f}},
      {"left", {0.35f, 0.0f}},     {"right", {-0.35f, 0.0f}},  {"up", {0.0f, 0.25f}},    {"down", {0.0f, -0.3f}},
      {"away", {-0.3f, 0.08f}},    {"aside", {-0.3f, 0.08f}},  {"up-left", {0.3f, 0.2f}}, {"up-right", {-0.3f, 0.2f}},
      {"down-left", {0.3f, -0.25f}}, {"down-right", {-0.3f, -0.25f}}, {"thinking", {-0.25f, 0.22f}},
  };
  auto it = targets.find(name);
  if (it == targets.end()) return std::nullopt;
  return it->second;
}

SchedulePlayer::Gaze SchedulePlayer::gazeAt(double t) const {
  // Each gaze holds from its start to its end, the eyes moving there and back in 0.15 s (a
  // saccade with its settling).
  constexpr double kMove = 0.15;
  Gaze g;
  for (const auto& s : schedule_.gaze) {
    if (t < s.start || t > s.end + kMove) continue;
    const auto target = gazeTarget(s.kind);
    if (!target) continue;
    const double in = std::clamp((t - s.start) / kMove, 0.0, 1.0), out = std::clamp((s.end + kMove - t) / kMove, 0.0, 1.0);
    const float w = float(std::min(in, out));
    const float e = w * w * (3.0f - 2.0f * w);
    g.yaw = glm::mix(g.yaw, target->yaw, e);
    g.pitch = glm::mix(g.pitch, target->pitch, e);
  }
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
}

void SchedulePlayer::jointsAt(double t, std::vector<glm::mat4>& joints) const {
  if (!rig_) {
    joints.clear();
    return;
  }
  std::vector<body::JointPose> pose = body::restPose(rig_->skeleton);
  if (body_.frameCount() > 0) {
    std::vector<body::JointPose> motion(body_.jointCount);
    body_.sample(float(t + lead_), motion);
    for (std::size_t j = 0; j < pose.size(); ++j) {
      const int k = bodyJoint_[j];
      if (k < 0) continue;
      pose[j].rotation = motion[std::size_t(k)].rotation;
      // Roots carry the motion's displacement from its own rest position.
      if (rig_->skeleton.joints[j].parent < 0)
        pose[j].translation += motion[std::size_t(k)].translation - bodyOffset_[std::size_t(k)];
    }
  }
  // A nod is two dips of the head, a shake three turns, easing in and out over the movement.
  for (const auto& h : schedule_.head) {
    if (t < h.start || t > h.end || head_ < 0) continue;
    const double u = (t - h.start) / std::max(h.end - h.start, 1e-3);
    const float ease = float(std::sin(3.14159265 * u));
    const bool shake = h.kind == "shake";
    const float angle = (shake ? 0.16f : 0.14f) * ease * float(std::sin(2.0 * 3.14159265 * u * (shake ? 1.5 : 1.0)));
    const glm::quat turn = glm::angleAxis(shake ? angle : std::abs(angle), shake ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
    pose[std::size_t(head_)].rotation = turn * pose[std::size_t(head_)].rotation;
    if (neck_ >= 0) pose[std::size_t(neck_)].rotation = glm::slerp(glm::quat(1, 0, 0, 0), turn, 0.4f) * pose[std::size_t(neck_)].rotation;
  }
  joints.resize(rig_->skeleton.size());
  body::localToModel(rig_->skeleton, pose, joints);
}

}  // namespace avatara::player
