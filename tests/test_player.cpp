// runtime/player: a performance played frame by frame from a typed schedule — the smile rises
// to its peak and goes, the lips meet on a bilabial, the head nods, the eyes turn, gestures
// spliced from a unit library stroke on their words — and evaluating a frame, gestures and all,
// allocates nothing.
#include <QtTest>


#include "fixtures/keyed_unit_library.h"
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "runtime/body/rig.h"
#include "runtime/core/angles.h"
#include "runtime/face/face_metrics.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/player/avatar_evaluator.h"
#include "runtime/player/performance_metrics.h"
#include "runtime/physics/mass_spring.h"
#include "plugins/assimp/assimp_clip_importer.h"
#include "runtime/player/clip_player.h"
#include "runtime/player/performance_player.h"
#include "test_support.h"

#include "support/allocation_count.h"

using namespace avatara;

namespace {

// A performance as the compile stage would make it: a few words with their visemes, a smile,
// a nod, a glance away and two gestures.
pipeline::Schedule sampleSchedule() {
  pipeline::Schedule s;
  s.duration = 3.0;
  s.words = {{"hello", 0.2, 0.8}, {"nice", 1.0, 1.4}, {"to", 1.4, 1.6}, {"meet", 1.6, 2.1}, {"you", 2.1, 2.6}};
  s.visemes = {{20, 0.0, 0.2, ""},  {5, 0.2, 0.3, "h"}, {14, 0.3, 0.45, "E"}, {4, 0.45, 0.55, "l"}, {13, 0.55, 0.8, "oU"},
               {20, 0.8, 1.0, ""},  {3, 1.0, 1.1, "n"}, {11, 1.1, 1.4, "aI"}, {3, 1.4, 1.5, "t"},  {18, 1.5, 1.6, "u:"},
               {1, 1.6, 1.72, "m"}, {17, 1.72, 2.1, "i:"}, {17, 2.1, 2.3, "j"}, {18, 2.3, 2.6, "u:"}, {20, 2.6, 3.0, ""}};
  s.expressions = {pipeline::expressionOver("joy", 1.0f, 0.2, 2.6)};
  s.head = {pipeline::headMovementAt("nod", 1.6)};
  s.gaze = {{"away", 1.0, 1.0, 1.4, 1.0f}};
  s.gestures = {pipeline::gestureStrokingAt("greeting", 0.2, 0.8f), pipeline::gestureStrokingAt("offer", 1.6, 1.0f)};
  return s;
}

// Twenty seconds of speech: forty words in phrases of six with a pause between.
pipeline::Schedule twentySecondsOfSpeech() {
  pipeline::Schedule s;
  s.duration = 20.0;
  double t = 0.3;
  for (int i = 0; i < 40; ++i) {
    s.words.push_back({"word", t, t + 0.35});
    t += (i % 6 == 5) ? 0.9 : 0.4;
  }
  return s;
}

}  // namespace

class TestPlayer : public QObject {
  Q_OBJECT

  std::optional<model::Avatar> avatar_;
  std::optional<face::FaceModel> face_;
  model::AvatarFrame rest_;

  face::FaceMeasurements measuredAt(player::PerformancePlayer& player, double t) {
    model::AvatarFrame frame = model::restFrame(*avatar_);
    player.evaluate(t, frame);
    return face::measure(*avatar_, *face_, rest_, frame);
  }

 private slots:
  void initTestCase() {
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY2(avatar.ok(), avatar.ok() ? "" : avatar.error().message.c_str());
    avatar_ = std::move(*avatar);
    auto face = face::loadFaceModel(*avatar_);
    QVERIFY2(face.ok(), face.ok() ? "" : face.error().message.c_str());
    face_ = std::move(*face);
    rest_ = model::restFrame(*avatar_);
  }

  // The eyes ride on the head joint; the skin around them — the lids and the socket — must ride
  // with it exactly, or a nod shows the eyeball in front of the lids (issue 18). Each eye's ring
  // of skin, out to twice the eyeball's radius, stays where the head carries it within 0.5 mm
  // through a nod and a shake, at their extremes.
  void theEyeSocketsRideWithTheHead() {
    const body::Rig& rig = *avatar_->rig();
    const auto head = rig.skeleton.find("head");
    QVERIFY(head);
    const std::size_t skin = *avatar_->meshIndex(rig.mesh);
    const auto eyes = std::find_if(rig.attachments.begin(), rig.attachments.end(), [](const auto& a) { return a.eyes; });
    QVERIFY(eyes != rig.attachments.end());
    const auto sides = body::eyeballs(avatar_->meshAt(*avatar_->meshIndex(eyes->mesh))->mesh.positions);
    const auto& restSkin = avatar_->meshAt(skin)->mesh.positions;
    pipeline::Schedule s;
    s.duration = 3.0;
    s.head = {pipeline::headMovementAt("nod", 0.5), pipeline::headMovementAt("shake", 1.8)};
    player::PerformancePlayer player(*avatar_, nullptr, s);
    float worst = 0.0f;
    for (double t = 0.3; t < 2.8; t += 0.1) {
      model::AvatarFrame frame = model::restFrame(*avatar_);
      player.evaluate(t, frame);
      const glm::mat4 carried = player.joints()[*head] * rig.inverseBind[*head];
      for (const body::Eyeball& eye : sides)
        for (std::size_t v = 0; v < restSkin.size(); ++v) {
          if (glm::distance(restSkin[v], eye.centre) > 2.0f * eye.radius) continue;
          worst = std::max(worst, glm::distance(frame.meshes[skin].positions[v], glm::vec3(carried * glm::vec4(restSkin[v], 1.0f))));
        }
    }
    QVERIFY2(worst < 0.0005f, qPrintable(QStringLiteral("the skin around an eye strays %1 mm from the head").arg(worst * 1000)));
  }

  // Blinks at a human rate, each a few hundred milliseconds with the lids closing on the eye,
  // the same for the same seed, and none when switched off.
  void blinksComeAtAHumanRate() {
    pipeline::Schedule s = twentySecondsOfSpeech();
    // and two glances away.
    s.gaze = {{"away", 6.0, 6.0, 7.0, 1.0f}, {"down", 13.0, 13.0, 14.0, 1.0f}};
    player::PerformancePlayer player(*avatar_, &*face_, s, {.audioDuration = 20.0, .tail = 0.0, .life = false});
    std::vector<player::Blink> blinks;
    for (const auto& b : player.blinks())
      if (b.start >= 0.0 && b.end() <= 20.0) blinks.push_back(b);
    player::PerformancePlayer still(*avatar_, &*face_, s, {.audioDuration = 20.0, .tail = 0.0, .blinks = false, .life = false});
    QVERIFY2(blinks.size() >= 4 && blinks.size() <= 8, qPrintable(QString("%1 blinks in 20 s").arg(blinks.size())));
    for (std::size_t i = 0; i < blinks.size(); ++i) {
      const double length = blinks[i].end() - blinks[i].start;
      QVERIFY2(length >= 0.1 && length <= 0.4, qPrintable(QString("a blink of %1 ms").arg(length * 1000)));
      // The lids come down over the eye at its middle, and are open again after it.
      const auto closed = measuredAt(player, blinks[i].start + blinks[i].closing + 0.5 * blinks[i].closed);
      QVERIFY(closed.eyelidGapLeft && closed.restEyelidGapLeft);
      QVERIFY2(*closed.eyelidGapLeft < 0.35f * *closed.restEyelidGapLeft,
               qPrintable(QString("the lid gap is %1 of rest mid-blink").arg(*closed.eyelidGapLeft / *closed.restEyelidGapLeft)));
      // (measured against the same moment without blinks: the lids also follow the eyes down)
      const auto open = measuredAt(player, blinks[i].end() + 0.05), unblinking = measuredAt(still, blinks[i].end() + 0.05);
      QVERIFY(*open.eyelidGapLeft > 0.9f * *unblinking.eyelidGapLeft);
    }
    player::PerformancePlayer same(*avatar_, &*face_, s, {.audioDuration = 20.0, .tail = 0.0, .life = false});
    QCOMPARE(same.blinks().size(), player.blinks().size());
    for (std::size_t i = 0; i < same.blinks().size(); ++i) QCOMPARE(same.blinks()[i].start, player.blinks()[i].start);
    player::PerformancePlayer other(*avatar_, &*face_, s, {.audioDuration = 20.0, .tail = 0.0, .life = false, .seed = 7});
    QVERIFY(other.blinks().size() != player.blinks().size() || other.blinks().front().start != player.blinks().front().start);
    QVERIFY(still.blinks().empty());
    // Without blinks the lids hold still, but for following the eyes on the two glances.
    for (double at = 0.5; at < 20.0; at += 0.25)
      if ((at < 5.9 || at > 7.3) && (at < 12.9 || at > 14.3)) QCOMPARE(*measuredAt(still, at).eyelidGapLeft, *measuredAt(still, 0.4).eyelidGapLeft);
  }

  // The head's and the hips' heights say whether the avatar stands: as at rest, laid down (a
  // Z-up capture played as Y-up) or upside down, in the frames and in the summary.
  void theHeightsShowWhetherTheAvatarStands() {
    const body::Rig& rig = *avatar_->rig();
    std::vector<glm::mat4> rest(rig.skeleton.size());
    for (std::size_t j = 0; j < rest.size(); ++j) rest[j] = glm::inverse(rig.inverseBind[j]);
    const model::AvatarFrame frame = model::restFrame(*avatar_);
    auto upright = [&](float degrees) {
      // Turned about the feet (x axis through the origin), as a wrong up axis turns a capture.
      const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(1, 0, 0));
      std::vector<glm::mat4> joints(rest.size());
      for (std::size_t j = 0; j < rest.size(); ++j) joints[j] = turn * rest[j];
      player::PerformanceMetrics metrics(*avatar_);
      metrics.record(0.0, frame, joints);
      const auto& m = metrics.frames().back();
      if (!m.headHeight || !m.hipsHeight) qFatal("no head or hips height");
      const std::string json = metrics.json(30.0);
      const auto at = json.find("\"leastUpright\":");
      if (at == std::string::npos) qFatal("no leastUpright in the summary");
      return std::stof(json.substr(at + 15));
    };
    const float standing = upright(0.0f), lying = upright(90.0f), headDown = upright(180.0f);
    qInfo("upright: standing %.3f, lying %.3f, upside down %.3f", double(standing), double(lying), double(headDown));
    QVERIFY(std::abs(standing - 1.0f) < 1e-3f);
    QVERIFY(std::abs(lying) < 0.15f);
    QVERIFY(headDown < -0.9f);
  }

  // When a blink has the lids down, they cover the eyes: no eyeball vertex is left without skin
  // in front of it — through twenty seconds of speech with the head moving and the eyes
  // looking about (the life layer), and two glances away.
  void closedLidsCoverTheEyes() {
    pipeline::Schedule s = twentySecondsOfSpeech();
    s.gaze = {{"away", 6.0, 6.0, 7.0, 1.0f}, {"down", 13.0, 13.0, 14.0, 1.0f}};
    player::PerformancePlayer player(*avatar_, &*face_, s, {.audioDuration = 20.0, .tail = 0.0});
    player::PerformanceMetrics metrics(*avatar_);
    model::AvatarFrame frame = model::restFrame(*avatar_);
    std::size_t closedFrames = 0, worst = 0;
    for (const player::Blink& b : player.blinks())
      for (double t = b.start + b.closing; t <= b.start + b.closing + b.closed; t += 0.01) {
        player.evaluate(t, frame);
        metrics.record(t, player, frame);
        const auto exposed = metrics.frames().back().exposedEyeball;
        QVERIFY2(exposed, qPrintable(QString("no closed-lid measure at %1 s").arg(t)));
        ++closedFrames, worst = std::max(worst, *exposed);
      }
    // The measure sees an open eye: the same moments without the blinks, measured as if closed.
    player::PerformancePlayer open(*avatar_, &*face_, s, {.audioDuration = 20.0, .tail = 0.0, .blinks = false});
    const player::Blink& first = player.blinks().front();
    const double mid = first.start + first.closing + 0.5 * first.closed;
    open.evaluate(mid, frame);
    metrics.record(mid, frame, open.joints(), open.gaze(), std::span(&first, 1));
    const std::size_t staring = metrics.frames().back().exposedEyeball.value_or(0);
    qInfo("%zu closed-lid frames, at most %zu eyeball vertices uncovered (%zu with the lids open)", closedFrames, worst, staring);
    QVERIFY(closedFrames >= 4);
    QVERIFY(staring > 100);
    QCOMPARE(worst, std::size_t(0));
  }

  // Between and during words the face lives (issue 18): the eyes scan the listener's face in
  // saccades of main-sequence length and look away as phrases begin, the upper lids follow the
  // eyes down, the head moves while speaking, the shoulders rise and fall with the breath; all
  // the same for the same seed, none of it when switched off.
  void theFaceLivesBetweenWords() {
    pipeline::Schedule s = twentySecondsOfSpeech();
    s.gaze = {{"down", 13.0, 13.0, 14.5, 1.0f}};
    const player::PerformanceOptions options{.audioDuration = 20.0, .tail = 0.0};
    player::PerformancePlayer player(*avatar_, &*face_, s, options);
    const std::size_t head = *avatar_->rig()->skeleton.find("head");
    const std::size_t clavicle = *avatar_->rig()->skeleton.find("clavicle_left");
    std::vector<float> yaw, pitch, headPitch, shoulder;
    model::AvatarFrame frame = model::restFrame(*avatar_);
    for (double at = 0.0; at < 20.0; at += 1.0 / 30.0) {
      player.evaluate(at, frame);
      yaw.push_back(player.gaze().yaw);
      pitch.push_back(player.gaze().pitch);
      const glm::vec3 forward = glm::mat3(player.joints()[head]) * glm::vec3(0, 0, 1);
      headPitch.push_back(forward.y);
      shoulder.push_back(player.joints()[clavicle][3].y);
    }
    // The eyes move: several shifts of at least half a degree, none holding longer than 3 s
    // while on the listener, and a few look-aways of several degrees.
    int shifts = 0, longest = 0, still = 0;
    float widest = 0.0f;
    for (std::size_t i = 1; i < yaw.size(); ++i) {
      const bool moved = std::hypot(yaw[i] - yaw[i - 1], pitch[i] - pitch[i - 1]) > 0.25f * kDegree;
      shifts += moved;
      still = moved ? 0 : still + 1;
      if (i < 13 * 30 || i > 15 * 30) longest = std::max(longest, still);
      widest = std::max(widest, std::abs(yaw[i]));
    }
    QVERIFY2(shifts >= 15, qPrintable(QString("%1 eye movements in 20 s").arg(shifts)));
    QVERIFY2(longest < 3 * 30, qPrintable(QString("the eyes held still for %1 frames").arg(longest)));
    QVERIFY2(widest > 5.0f * kPiF / 180.0f && widest < 0.6f, qPrintable(QString("widest look-away %1 rad").arg(widest)));
    for (const player::Saccade& sac : player.life().saccades()) {
      const double degrees = std::hypot(sac.yaw, sac.pitch) * 180.0 / kPi;
      QVERIFY(sac.duration >= 0.02 && sac.duration <= 0.021 + 0.0022 * (degrees + 13.0) + 1e-6);
    }
    // Looking down, the upper lids come down with the eyes.
    const auto ahead = measuredAt(player, 12.0), down = measuredAt(player, 13.8);
    QVERIFY2(*down.eyelidGapLeft < 0.8f * *ahead.eyelidGapLeft,
             qPrintable(QString("lid gap %1 mm looking down, %2 mm ahead").arg(*down.eyelidGapLeft * 1e3).arg(*ahead.eyelidGapLeft * 1e3)));
    // The head moves by a degree or more while speaking; the shoulders rise and fall.
    const auto [lowHead, highHead] = std::minmax_element(headPitch.begin(), headPitch.end());
    QVERIFY2(*highHead - *lowHead > 0.02f, qPrintable(QString("head pitch range %1").arg(*highHead - *lowHead)));
    const auto [lowShoulder, highShoulder] = std::minmax_element(shoulder.begin(), shoulder.end());
    QVERIFY2(*highShoulder - *lowShoulder > 0.001f && *highShoulder - *lowShoulder < 0.01f,
             qPrintable(QString("the shoulder rises %1 mm").arg((*highShoulder - *lowShoulder) * 1e3)));
    // Seeded and switchable.
    player::PerformancePlayer same(*avatar_, &*face_, s, options), quiet(*avatar_, &*face_, s, {.audioDuration = 20.0, .tail = 0.0, .life = false});
    QCOMPARE(same.life().saccades().size(), player.life().saccades().size());
    quiet.evaluate(1.0, frame);
    const glm::mat4 stillShoulder = quiet.joints()[clavicle];
    for (double at : {2.0, 7.5, 16.0}) {
      same.evaluate(at, frame);
      player.evaluate(at, frame);
      QCOMPARE(same.gaze().yaw, player.gaze().yaw);
      quiet.evaluate(at, frame);
      QCOMPARE(quiet.gaze().yaw, 0.0f);
      QVERIFY(quiet.joints()[clavicle] == stillShoulder);
    }
    QVERIFY(quiet.life().empty());
    // The eyes converge on the listener: with the player's vergence each cornea's front sits
    // nearer the midline than when the eyes look parallel.
    const std::size_t eyes = avatar_->meshIndex("eyes").value();
    const auto& restEyes = avatar_->meshAt(eyes)->mesh.positions;
    player::AvatarEvaluator evaluator(*avatar_, nullptr);
    std::vector<glm::mat4> restJoints;
    for (const glm::mat4& inverse : avatar_->rig()->inverseBind) restJoints.push_back(glm::inverse(inverse));
    model::AvatarFrame converged = model::restFrame(*avatar_), parallel = converged;
    evaluator.evaluate(nullptr, restJoints, parallel);
    evaluator.convergeAt(1.0f);
    QCOMPARE(evaluator.vergence(), player.vergence());
    evaluator.evaluate(nullptr, restJoints, converged);
    QVERIFY(player.vergence() > 0.5f * kDegree && player.vergence() < 3.0f * kDegree);
    QCOMPARE(quiet.vergence(), 0.0f);
    for (int side = 0; side < 2; ++side) {
      std::size_t front = 0;
      for (std::size_t v = 0; v < restEyes.size(); ++v)
        if ((restEyes[v].x >= 0) == bool(side) && ((restEyes[front].x >= 0) != bool(side) || restEyes[v].z > restEyes[front].z)) front = v;
      const float inward = std::abs(parallel.meshes[eyes].positions[front].x) - std::abs(converged.meshes[eyes].positions[front].x);
      QVERIFY2(inward > 0.0001f, qPrintable(QString("side %1 turned in %2 m").arg(side).arg(inward)));
    }
  }

  void theSmileRisesAndGoes() {
    pipeline::Schedule s;
    s.duration = 3.0;
    s.expressions = {pipeline::expressionOver("joy", 1.0f, 1.0, 1.5)};
    player::PerformancePlayer player(*avatar_, &*face_, s, {.life = false});
    const auto before = measuredAt(player, 0.5), peak = measuredAt(player, 1.3), after = measuredAt(player, 2.5);
    QVERIFY(before.mouthCornerLeft->y < 1e-5f);
    QVERIFY2(peak.mouthCornerLeft->y > 0.003f && peak.mouthCornerRight->y > 0.003f,
             qPrintable(QString("corners rose %1 / %2 m").arg(peak.mouthCornerLeft->y).arg(peak.mouthCornerRight->y)));
    QVERIFY(std::abs(after.mouthCornerLeft->y) < 1e-5f);
  }

  void theLipsMeetOnABilabial() {
    pipeline::Schedule s = sampleSchedule();
    s.expressions.clear();  // speech alone (a smile on top is issue 18's: it keeps the lips apart)
    player::PerformancePlayer player(*avatar_, &*face_, s);
    const auto m = measuredAt(player, 1.66), open = measuredAt(player, 1.25);
    QVERIFY2(*m.lipGap < *open.lipGap - 0.004f, qPrintable(QString("lip gap %1 on 'm', %2 on 'aI'").arg(*m.lipGap).arg(*open.lipGap)));
    QVERIFY2(*m.lipGap - *m.restLipGap < 0.002f, qPrintable(QString("lips %1 m apart beyond rest").arg(*m.lipGap - *m.restLipGap)));
  }

  void theHeadNodsAndTheEyesTurn() {
    player::PerformancePlayer player(*avatar_, &*face_, sampleSchedule(), {.life = false});
    const std::size_t head = *avatar_->rig()->skeleton.find("head");
    model::AvatarFrame frame = model::restFrame(*avatar_);
    player.evaluate(1.5, frame);
    const glm::mat4 before = player.joints()[head];
    player.evaluate(1.6 + 0.175, frame);  // a quarter into the nod: the first dip
    const glm::mat4 during = player.joints()[head];
    const glm::vec3 forwardBefore = glm::mat3(before) * glm::vec3(0, 0, 1), forwardDuring = glm::mat3(during) * glm::vec3(0, 0, 1);
    QVERIFY2(forwardDuring.y < forwardBefore.y - 0.05f, "the face does not dip");
    player.evaluate(1.2, frame);
    QVERIFY(player.gaze().yaw < -0.2f);  // "away" is toward the avatar's right
    player.evaluate(2.5, frame);
    QCOMPARE(player.gaze().yaw, 0.0f);
  }

  // The held head actions go where their names say, on the avatar's own sides (its left is
  // +x): a tilt to the left tips the top of the head toward the left shoulder, a turn to the left
  // faces the left, up and down lift and lower the face; each holds and comes back.
  void headActionsGoWhereTheirNamesSay() {
    const std::size_t head = *avatar_->rig()->skeleton.find("head");
    auto headAt = [&](const char* action, double t) {
      pipeline::Schedule s;
      s.duration = 2.0;
      s.head.push_back({action, 0.2, 0.2, 1.4, 1.0f});
      player::PerformancePlayer player(*avatar_, &*face_, s, {.life = false});
      model::AvatarFrame frame = model::restFrame(*avatar_);
      player.evaluate(t, frame);
      return player.joints()[head];
    };
    const glm::mat3 rest(headAt("tilt-left", 0.0));
    auto moved = [&](const char* action, const glm::vec3& axis) { return glm::mat3(headAt(action, 0.8)) * axis - rest * axis; };
    const glm::vec3 up(0, 1, 0), forward(0, 0, 1);
    QVERIFY2(moved("tilt-left", up).x > 0.1f, "tilt-left does not tip the head to its left");
    QVERIFY2(moved("tilt-right", up).x < -0.1f, "tilt-right does not tip the head to its right");
    QVERIFY2(moved("turn-left", forward).x > 0.2f, "turn-left does not face the left");
    QVERIFY2(moved("turn-right", forward).x < -0.2f, "turn-right does not face the right");
    QVERIFY2(moved("up", forward).y > 0.1f && moved("down", forward).y < -0.1f, "up and down do not lift and lower the face");
    QVERIFY(moved("down-left", forward).x > 0.1f && moved("down-left", forward).y < -0.1f);
    // Back where it was once the movement ends.
    const glm::mat3 after(headAt("turn-left", 1.6));
    QVERIFY(glm::length(after * forward - rest * forward) < 1e-4f);
  }

  // The hair (issue 16): its static roots exactly where the head carries them, its ends swinging
  // behind a shake and settling, never inside the head's or neck's capsules, the same motion for
  // the same schedule.
  void theHairSwingsFromItsRootsAndStaysOutOfTheHead() {
    pipeline::Schedule s;
    s.duration = 4.0;
    s.head.push_back({"shake", 0.3, 0.5, 1.3, 1.5f, 3});
    s.head.push_back({"nod", 2.0, 2.2, 2.8, 1.5f, 2});
    QString failure;  // the first thing wrong, checked after each run (QVERIFY returns from a lambda)
    const auto run = [&](std::vector<std::vector<glm::vec3>>& tips, double& lag) {
      player::PerformancePlayer player(*avatar_, &*face_, s, {.life = false});
      model::AvatarFrame frame = model::restFrame(*avatar_);
      const std::size_t hair = *avatar_->meshIndex("hair");
      const model::DynamicMesh& d = avatar_->findPart("hair")->motion.dynamics.front();
      lag = 0.0;
      for (int f = 0; f <= 30 * 4; ++f) {
        const double t = f / 30.0;
        player.evaluate(t, frame);
        const player::AccessoryDynamics& dynamics = player.dynamics();
        const physics::MassSpring& system = dynamics.system(0);
        // Where the head carries each particle rigidly: the rest particle by the head's skinning.
        const std::size_t head = *avatar_->rig()->skeleton.find("head");
        const glm::mat4 carry = player.joints()[head] * avatar_->rig()->inverseBind[head];
        for (std::size_t i = 0; i < d.particles.size(); ++i) {
          const glm::vec3 carried(carry * glm::vec4(d.particles[i], 1.0f));
          const float off = glm::distance(system.positions()[i], carried);
          if (d.isStatic[i] && off >= 1e-5f && failure.isEmpty()) failure = QString("a root %1 mm off at %2 s").arg(off * 1000.0f).arg(t);
          if (!d.isStatic[i]) lag = std::max(lag, double(off));
          if (!d.isStatic[i])
            for (const physics::Capsule& c : dynamics.colliders()) {
              const glm::vec3 ab = c.b - c.a;
              const float k = glm::dot(ab, ab) > 0 ? std::clamp(glm::dot(system.positions()[i] - c.a, ab) / glm::dot(ab, ab), 0.0f, 1.0f) : 0.0f;
              if (glm::distance(system.positions()[i], c.a + k * ab) < c.radius - 1e-4f && failure.isEmpty())
                failure = QString("a particle inside a capsule at %1 s").arg(t);
            }
        }
        // The frame's hair mesh follows the particles: a tip's two vertices straddle its particle.
        const std::size_t tipVertex = frame.meshes[hair].positions.size() - 1;
        const glm::vec3 middle = 0.5f * (frame.meshes[hair].positions[tipVertex] + frame.meshes[hair].positions[tipVertex - 1]);
        if (glm::distance(middle, system.positions().back()) > 1e-4f && failure.isEmpty()) failure = QString("the mesh left its strand at %1 s").arg(t);
        tips.push_back({system.positions().begin(), system.positions().end()});
      }
    };
    std::vector<std::vector<glm::vec3>> first, second;
    double lag = 0.0, again = 0.0;
    run(first, lag);
    QVERIFY2(failure.isEmpty(), qPrintable(failure));
    run(second, again);
    // The ends lag behind the head's turns (a shake's 1.5 × its usual 21°), by centimetres.
    QVERIFY2(lag > 0.005 && lag < 0.08, qPrintable(QString("%1 mm").arg(lag * 1000.0)));
    QVERIFY(first == second);  // deterministic
    // Settled again a second after the nod: the last frame's particles barely move.
    double still = 0.0;
    for (std::size_t i = 0; i < first.back().size(); ++i) still = std::max(still, double(glm::distance(first.back()[i], first[first.size() - 2][i])));
    QVERIFY2(still < 0.001, qPrintable(QString("%1 mm a frame").arg(still * 1000.0)));
  }

  // Through the captured clips the sample plays — CMU's walk and the boxing guard's fast turns
  // and punches — hair and scarf stay out of the body's capsules on every frame and hang from
  // the body (the scarf's ends below its band, within their length of the neck); the scarf's
  // ends swing and stay in one piece (no thread of it, a spring along an edge, stretched past a bound: a quarter in the walk).
  void hairAndScarfHoldThroughTheCapturedClips_data() {
    QTest::addColumn<QString>("clip");
    QTest::addColumn<double>("from");
    QTest::addColumn<double>("to");
    QTest::addColumn<double>("stretch");  // the most a thread of the scarf may stretch
    QTest::newRow("walk") << "BVH/01_01.bvh" << 0.0 << 6.0 << 0.25;
    // The guard's fists press the ends against the chest right under their carried tops.
    QTest::newRow("boxing") << "BVH/Boxing_Toes.bvh" << 2.0 << 8.0 << 0.75;
  }

  void hairAndScarfHoldThroughTheCapturedClips() {
    QFETCH(QString, clip);
    QFETCH(double, from);
    QFETCH(double, to);
    QFETCH(double, stretch);
    auto source = plugins::clipImporters().read(test::dataFile(clip.toStdString()));
    QVERIFY2(source.ok(), source.ok() ? "" : source.error().message.c_str());
    auto player = player::ClipPlayer::create(*avatar_, *source, clip.toStdString());
    QVERIFY2(player.ok(), player.ok() ? "" : player.error().message.c_str());
    QCOMPARE(player->dynamics().size(), std::size_t(2));  // the hair, then the scarf
    const model::DynamicMesh& scarf = avatar_->findPart("scarf")->motion.dynamics.front();
    const model::DynamicMesh* definitions[2] = {&avatar_->findPart("hair")->motion.dynamics.front(), &scarf};
    const std::size_t neck = *avatar_->rig()->skeleton.find("neck");
    model::AvatarFrame frame = model::restFrame(*avatar_);
    QString failure;
    double swing = 0.0;
    double worst[2] = {0.0, 0.0};
    std::vector<glm::vec3> before;
    for (double t = from; t <= to; t += 1.0 / 30.0) {
      player->evaluate(t, frame);
      const player::AccessoryDynamics& dynamics = player->dynamics();
      for (std::size_t m = 0; m < dynamics.size(); ++m) {
        const physics::MassSpring& system = dynamics.system(m);
        for (const physics::Spring& spring : system.springs()) {
          if (definitions[m]->isStatic[spring.i] && definitions[m]->isStatic[spring.j]) continue;
          const double stretched = std::abs(glm::distance(system.positions()[spring.i], system.positions()[spring.j]) - spring.rest) / spring.rest;
          // Along the cloth, not across a fold; once the first frame's start afresh (settled with
          // the arms wherever the clip has them) has passed.
          if (t > from + 0.2 && spring.kind == physics::SpringKind::Structural) worst[m] = std::max(worst[m], stretched);
        }
        const auto gap = [](const glm::vec3& p, const physics::Capsule& c) {  // < 0 inside
          const glm::vec3 ab = c.b - c.a;
          const float k = glm::dot(ab, ab) > 0 ? std::clamp(glm::dot(p - c.a, ab) / glm::dot(ab, ab), 0.0f, 1.0f) : 0.0f;
          return glm::distance(p, c.a + k * ab) - c.radius;
        };
        const auto& colliders = dynamics.colliders();
        for (std::size_t i = 0; i < system.size(); ++i) {
          // Static particles are where the body carries them (hair roots lie in the head's).
          if (definitions[m]->isStatic[i]) continue;
          const glm::vec3& p = system.positions()[i];
          for (std::size_t c = 0; c < colliders.size(); ++c) {
            const float depth = -gap(p, colliders[c]);
            // Two millimetres' give. The capsules stand in for the skin: the head's is the median
            // distance of the skin the head carries, which since the face is the head's
            // (area-weighted envelopes) lies 8 mm outside the scalp (9.7 cm against 8.9). And
            // where the body presses on itself there is no room: in the guard a glove's finger
            // meets the head at 7.27 s and the hair between them, pushed out of the finger, lies
            // 2.8 mm in the head's capsule — pinched, so allowed to 5 mm, still outside the scalp.
            bool pinched = false;
            for (std::size_t o = 0; o < colliders.size() && !pinched; ++o) pinched = o != c && gap(p, colliders[o]) < 3e-3f;
            if (depth > (pinched ? 5e-3f : 2e-3f) && failure.isEmpty())
              failure = QString("a particle of system %1 %2 mm inside a capsule at %3 s").arg(m).arg(double(depth) * 1e3, 0, 'f', 1).arg(t);
          }
        }
      }
      const auto& ends = dynamics.system(1).positions();
      const glm::vec3 neckAt(player->joints()[neck][3]);
      float bandBottom = INFINITY;
      for (std::size_t i = 0; i < ends.size(); ++i)
        if (scarf.isStatic[i]) bandBottom = std::min(bandBottom, ends[i].y);
      for (std::size_t i = 0; i < ends.size(); ++i) {
        if (glm::distance(ends[i], neckAt) > 0.45f && failure.isEmpty()) failure = QString("the scarf left the neck at %1 s").arg(t);
        if (!scarf.isStatic[i] && ends[i].y > bandBottom + 0.02f && failure.isEmpty()) failure = QString("a scarf end rose over its band at %1 s").arg(t);
      }
      // How far the ends move relative to the neck from frame to frame.
      std::vector<glm::vec3> relative;
      for (const glm::vec3& p : ends) relative.push_back(p - neckAt);
      if (!before.empty())
        for (std::size_t i = 0; i < relative.size(); ++i) swing = std::max(swing, double(glm::distance(relative[i], before[i])));
      before = relative;
    }
    QVERIFY2(failure.isEmpty(), qPrintable(failure));
    qInfo("the scarf's ends move up to %.1f mm a frame against the neck; springs stretched at worst %.0f %% (hair), %.0f %% (scarf)",
          swing * 1e3, worst[0] * 100.0, worst[1] * 100.0);
    QVERIFY(swing > 0.002);
    QVERIFY2(worst[1] < stretch, qPrintable(QString("the scarf stretched %1 %").arg(worst[1] * 100.0)));
  }

  void theEyesTurnInTheirSockets() {
    // Looking left: the front of each eyeball (its cornea) moves toward the avatar's left; the
    // eyes' centres stay where they were.
    pipeline::Schedule s;
    s.duration = 2.0;
    s.gaze = {{"left", 0.5, 0.5, 1.5, 1.0f}};
    player::PerformancePlayer player(*avatar_, &*face_, s);
    const std::size_t eyes = avatar_->meshIndex("eyes").value();
    model::AvatarFrame ahead = model::restFrame(*avatar_), turned = ahead;
    player.evaluate(0.2, ahead);
    player.evaluate(1.0, turned);
    const auto& rest = avatar_->meshAt(eyes)->mesh.positions;
    for (int side = 0; side < 2; ++side) {
      std::size_t front = 0;
      for (std::size_t v = 0; v < rest.size(); ++v)
        if ((rest[v].x >= 0) == bool(side) && ((rest[front].x >= 0) != bool(side) || rest[v].z > rest[front].z)) front = v;
      const glm::vec3 moved = turned.meshes[eyes].positions[front] - ahead.meshes[eyes].positions[front];
      QVERIFY2(moved.x > 0.003f, qPrintable(QString("side %1 moved %2 m").arg(side).arg(moved.x)));
    }
  }

  void gesturesStrokeOnTheirWordsAndTheTimelineLeadsThem() {
    test::KeyedUnitLibrary library(avatar_->rig()->skeleton, {"rest.xml", "wave.xml", "offer.xml"});
    player::PerformancePlayer player(*avatar_, &*face_, sampleSchedule(), {2.8});
    auto realised = player.realiseGestures(library);
    QVERIFY2(realised.ok(), realised.ok() ? "" : realised.error().message.c_str());
    const player::BodyLanguage& body = **realised;
    QCOMPARE(body.splice.units.size(), std::size_t(2));
    // The wave prepares for 0.62 s and strokes on "hello" at 0.2 s: the video starts early.
    QVERIFY(std::abs(body.lead - 0.42) < 1e-6);
    QCOMPARE(player.begin(), -body.lead);
    for (const auto& u : body.splice.units) QVERIFY(std::abs((u.stroke - body.lead) - u.requested + body.lead) < 1.0 / 30.0);
    QCOMPARE(player.end(), 3.0 + 0.4);  // the schedule outlasts the audio here
    QCOMPARE(player.frameCount(30.0), std::size_t(std::ceil((player.end() - player.begin()) * 30.0 - 1e-9)));
    // The right hand is up at the wave's stroke and down before it starts.
    const std::size_t hand = *avatar_->rig()->skeleton.find("hand_right");
    model::AvatarFrame frame = model::restFrame(*avatar_);
    player.evaluate(player.begin(), frame);
    const float low = player.joints()[hand][3].y;
    player.evaluate(0.2, frame);
    const float high = player.joints()[hand][3].y;
    QVERIFY2(high > low + 0.25f, qPrintable(QString("the hand rose %1 m for the wave").arg(high - low)));
  }

  void evaluatingAFrameAllocatesNothing() {
    test::KeyedUnitLibrary library(avatar_->rig()->skeleton, {"rest.xml", "wave.xml", "offer.xml"});
    player::PerformancePlayer player(*avatar_, &*face_, sampleSchedule(), {2.8});
    QVERIFY(player.realiseGestures(library).ok());
    model::AvatarFrame frame = model::restFrame(*avatar_);
    player.evaluate(player.begin(), frame);  // the first frame may size the scratch buffers
    const long before = test::allocationCount();
    const std::size_t frames = player.frameCount(30.0);
    for (std::size_t f = 0; f < frames; ++f) player.evaluate(player.timeOfFrame(f, 30.0), frame);
    const long made = test::allocationCount() - before;
    QVERIFY2(made == 0, qPrintable(QString("%1 allocations over %2 frames").arg(made).arg(frames)));
    // And the count does see allocations: building the player's own storage makes some.
    const long again = test::allocationCount();
    player::PerformancePlayer another(*avatar_, &*face_, sampleSchedule());
    QVERIFY(test::allocationCount() > again);
  }

  void withoutAFaceTheBodyStillPlays() {
    player::PerformancePlayer player(*avatar_, nullptr, sampleSchedule());
    model::AvatarFrame frame = model::restFrame(*avatar_);
    player.evaluate(1.0, frame);
    QVERIFY(player.facePose().values.empty());
    QCOMPARE(player.joints().size(), avatar_->rig()->skeleton.size());
  }
};

QTEST_APPLESS_MAIN(TestPlayer)
#include "test_player.moc"
