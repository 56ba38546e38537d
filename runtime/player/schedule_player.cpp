#include "runtime/player/schedule_player.h"

#include <cmath>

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
