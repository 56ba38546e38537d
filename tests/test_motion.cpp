// runtime/motion without a database: splicing hand-keyed units so each stroke lands on its
// requested time, rest motion filling the gaps and the end, functions nobody performs refused
// by name, and blends that keep the body continuous.
#include <QtTest>

#include <cmath>

#include "fixtures/keyed_unit_library.h"
#include "fixtures/sample_files.h"
#include "runtime/motion/blend.h"
#include "runtime/motion/splicer.h"

using namespace avatara;

namespace {

// Joint positions of every frame.
std::vector<std::vector<glm::vec3>> jointPaths(const body::Skeleton& skeleton, const body::Clip& clip) {
  std::vector<std::vector<glm::vec3>> out;
  std::vector<glm::mat4> m(skeleton.size());
  for (std::size_t f = 0; f < clip.frameCount(); ++f) {
    body::localToModel(skeleton, clip.frame(f), m);
    std::vector<glm::vec3>& p = out.emplace_back();
    for (const glm::mat4& t : m) p.push_back(glm::vec3(t[3]));
  }
  return out;
}

// The largest joint-position step between consecutive frames, in metres.
float largestStep(const body::Skeleton& skeleton, const body::Clip& clip) {
  const auto paths = jointPaths(skeleton, clip);
  float step = 0.0f;
  for (std::size_t f = 1; f < paths.size(); ++f)
    for (std::size_t j = 0; j < skeleton.size(); ++j) step = std::max(step, glm::length(paths[f][j] - paths[f - 1][j]));
  return step;
}

// A pop: a frame whose step is far larger than the steps on either side of it (a seam where one
// motion is swapped for another instead of blended). Returns the worst ratio found.
float worstPop(const body::Skeleton& skeleton, const body::Clip& clip) {
  const auto paths = jointPaths(skeleton, clip);
  float worst = 0.0f;
  for (std::size_t f = 2; f + 1 < paths.size(); ++f)
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
      const float step = glm::length(paths[f][j] - paths[f - 1][j]);
      const float around = std::max(glm::length(paths[f - 1][j] - paths[f - 2][j]), glm::length(paths[f + 1][j] - paths[f][j]));
      if (step > 0.01f) worst = std::max(worst, step / std::max(around, 1e-4f));
    }
  return worst;
}

}  // namespace

class TestMotion : public QObject {
  Q_OBJECT

  std::unique_ptr<test::KeyedUnitLibrary> library_;

 private slots:
  void initTestCase() {
    library_ = std::make_unique<test::KeyedUnitLibrary>(test::sampleBiped(),
                                                        std::initializer_list<const char*>{"rest.xml", "wave.xml", "offer.xml", "point.xml", "beat.xml"});
  }

  void strokesLandOnTheirTimes() {
    const std::vector<motion::GestureRequest> requests = {{"greeting", 0.8f, 1.0}, {"offer", 1.0f, 2.6}, {"emphasis-beat", 1.0f, 4.0}};
    auto spliced = motion::splice(*library_, requests);
    QVERIFY2(spliced.ok(), spliced.ok() ? "" : spliced.error().message.c_str());
    QCOMPARE(spliced->units.size(), std::size_t(3));
    for (std::size_t i = 0; i < requests.size(); ++i) {
      QCOMPARE(spliced->units[i].function, requests[i].function);
      QVERIFY2(std::abs(spliced->units[i].stroke - requests[i].stroke) < 1.0 / 30.0,
               qPrintable(QString("%1: stroke at %2 s, asked %3 s").arg(QString::fromStdString(requests[i].function))
                              .arg(spliced->units[i].stroke).arg(requests[i].stroke)));
    }
    // Rest before the first gesture and after the last: the clip outlasts the last retraction.
    QVERIFY(spliced->clip.duration() > spliced->units.back().end);
    QVERIFY(spliced->units.front().fromRest);
  }

  void aStrokeTooEarlyToPrepareIsSpedUpAndLandsLateOnlyBeyondTheCap() {
    // The wave needs 0.62 s to prepare; asked at 0.3 s it is sped up to the cap and lands late.
    auto spliced = motion::splice(*library_, std::vector<motion::GestureRequest>{{"greeting", 0.8f, 0.3}});
    QVERIFY(spliced.ok());
    const auto& u = spliced->units[0];
    QVERIFY(u.speedUp <= 1.8 + 1e-9);
    QVERIFY(u.stroke >= 0.3);
    QVERIFY(std::abs(u.stroke - 0.62 / 1.8) < 0.02);
  }

  void theBodyMovesWithoutJumps() {
    auto spliced = motion::splice(*library_, std::vector<motion::GestureRequest>{{"greeting", 0.8f, 1.0}, {"point-addressee", 1.0f, 1.9}});
    QVERIFY2(spliced.ok(), spliced.ok() ? "" : spliced.error().message.c_str());
    // Blends and warps change speed smoothly: no frame moves a joint several times as far as the
    // frames either side of it do.
    const float pop = worstPop(library_->skeleton(), spliced->clip);
    QVERIFY2(pop < 2.0f, qPrintable(QString("a joint steps %1 times as far as in the frames around it").arg(pop)));
    // The measure sees a seam: the same clip cut to its first frame at the wave's stroke.
    body::Clip cut = spliced->clip;
    const std::size_t seam = std::size_t(spliced->units[0].stroke * 30.0), n = cut.jointCount;  // the hand is up
    for (std::size_t f = seam; f < cut.frameCount(); ++f) std::copy_n(cut.poses.begin(), n, cut.poses.begin() + f * n);
    QVERIFY(worstPop(library_->skeleton(), cut) > 5.0f);
  }

  void anUnknownFunctionIsNamedWithWhatThereIs() {
    auto spliced = motion::splice(*library_, std::vector<motion::GestureRequest>{{"juggling", 1.0f, 1.0}});
    QVERIFY(!spliced.ok());
    const std::string& m = spliced.error().message;
    QVERIFY2(m.find("'juggling'") != std::string::npos && m.find("greeting") != std::string::npos, m.c_str());
  }

  void noRequestsIsRestForTheDuration() {
    motion::SpliceOptions options;
    options.duration = 3.0;
    auto spliced = motion::splice(*library_, {}, options);
    QVERIFY(spliced.ok());
    QVERIFY(spliced->units.empty());
    QVERIFY(spliced->clip.duration() >= 3.0f - 1e-4f);
    QVERIFY(largestStep(library_->skeleton(), spliced->clip) < 0.01f);  // breathing, not gesturing
  }

  void aNegativeOrNonFiniteStrokeIsRefused() {
    for (double t : {-1.0, double(std::nan("")), double(INFINITY)}) {
      auto spliced = motion::splice(*library_, std::vector<motion::GestureRequest>{{"greeting", 1.0f, t}});
      QVERIFY(!spliced.ok());
      QVERIFY(spliced.error().message.find("stroke time") != std::string::npos);
    }
  }

  void blendingIsShortestArcAndEndsExactly() {
    const body::Skeleton& skeleton = library_->skeleton();
    std::vector<body::JointPose> a = body::restPose(skeleton), b = a, out(a.size());
    b[0].translation += glm::vec3(1, 0, 0);
    b[1].rotation = -glm::angleAxis(0.5f, glm::vec3(0, 1, 0));  // the same turn, as the far quaternion
    motion::blendPoses(a, b, 0.0f, out);
    QCOMPARE(out[0].translation, a[0].translation);
    motion::blendPoses(a, b, 1.0f, out);
    QVERIFY(glm::length(out[0].translation - b[0].translation) < 1e-6f);
    motion::blendPoses(a, b, 0.5f, out);
    // Half of a 0.5 rad turn, not the long way round.
    QVERIFY(std::abs(glm::angle(out[1].rotation * glm::inverse(a[1].rotation)) - 0.25f) < 1e-3f);
  }
};

QTEST_APPLESS_MAIN(TestMotion)
#include "test_motion.moc"
