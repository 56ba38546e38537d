// The motion database as its users rely on it: imports that are whole or absent even when the
// process is killed, annotations that two annotators can write at once, old files that migrate,
// foreign files that are refused, transitions that do not jump, and spliced gestures whose
// strokes land on the requested times.
#include <QtTest>

#include <fstream>
#include <sstream>

#include <glm/gtc/quaternion.hpp>
#include <sqlite3.h>

#include "cli_support.h"
#include "motiondb/clip_codec.h"
#include "motiondb/clip_import.h"
#include "motiondb/database.h"
#include "motiondb/database_unit_library.h"
#include "motiondb/pose_features.h"
#include "motiondb/transition_graph.h"
#include "motiondb/schema.h"
#include "motiondb/segmentation.h"
#include "runtime/core/easing.h"
#include "runtime/body/bvh.h"
#include "runtime/body/keyframe_clip.h"
#include "runtime/body/rig.h"
#include "runtime/motion/blend.h"
#include "runtime/motion/splicer.h"
#include "fixtures/motion_database.h"
#include "test_support.h"

using namespace avatara;
using motiondb::Database;

namespace {

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

using test::count;
using test::importCapture;
using test::importGestures;
using test::makeDatabase;

std::vector<glm::vec3> worldPositions(const body::Skeleton& skeleton, std::span<const body::JointPose> pose) {
  std::vector<glm::mat4> model(skeleton.size());
  body::localToModel(skeleton, pose, model);
  std::vector<glm::vec3> out;
  for (const auto& m : model) out.emplace_back(m[3]);
  return out;
}

float largestStep(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  float step = 0;
  for (std::size_t j = 0; j < a.size(); ++j) step = std::max(step, glm::length(a[j] - b[j]));
  return step;
}

// A long BVH: 01_01's motion played `times` over, so an import takes long enough to be killed in.
std::filesystem::path longCapture(const QTemporaryDir& dir, int times) {
  const std::string text = readText(test::dataFile("BVH/01_01.bvh"));
  const std::size_t motion = text.find("MOTION");
  const std::size_t frameTime = text.find("Frame Time:", motion);
  const std::size_t data = text.find('\n', frameTime) + 1;
  const std::string frames = text.substr(data);
  const int count = std::count(frames.begin(), frames.end(), '\n');
  std::ostringstream out;
  out << text.substr(0, motion) << "MOTION\nFrames: " << count * times << "\n" << text.substr(frameTime, data - frameTime);
  for (int i = 0; i < times; ++i) out << frames;
  const std::filesystem::path file = dir.filePath("long.bvh").toStdString();
  std::ofstream(file) << out.str();
  return file;
}

}  // namespace

class TestMotionDb : public QObject {
  Q_OBJECT

 private slots:
  void importStoresClipUnitsAndFeatures() {
    QTemporaryDir dir;
    Database db = makeDatabase(dir.filePath("m.db"));
    QCOMPARE(db.schemaVersion(), motiondb::kSchemaVersion);
    importCapture(db, "BVH/01_01.bvh");
    QCOMPARE(count(db, "clips"), 1);
    QCOMPARE(count(db, "features"), 1);
    QVERIFY(count(db, "units") > 3);
    // The stored frames decode to the retargeted motion (rotations to int16 precision).
    auto stored = db.clipMotion(1);
    QVERIFY(stored.ok());
    const auto path = test::dataFile("BVH/01_01.bvh");
    auto motion = body::readBvh(path);
    auto original = motiondb::capturedClip(db, path, motion->skeleton, motion->toClip("01_01"));
    QCOMPARE(stored->frameCount(), original->clip.frameCount());
    double worst = 0;  // radians
    for (std::size_t i = 0; i < stored->poses.size(); ++i) {
      glm::quat a = stored->poses[i].rotation, b = original->clip.poses[i].rotation;
      if (glm::dot(a, b) < 0) b = -b;
      worst = std::max(worst, 4.0 * std::asin(std::min(1.0, double(glm::length(glm::vec4(a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w))) / 2)));
    }
    QVERIFY2(worst < glm::radians(0.01), qPrintable(QString::number(glm::degrees(worst))));
    auto report = db.check();
    QVERIFY(report.ok() && report->problems.empty());
  }

  void reimportingTheSameFileIsANoOp() {
    QTemporaryDir dir;
    Database db = makeDatabase(dir.filePath("m.db"));
    importCapture(db, "BVH/01_01.bvh");
    const long long units = count(db, "units");
    const auto path = test::dataFile("BVH/01_01.bvh");
    auto motion = body::readBvh(path);
    auto clip = motiondb::capturedClip(db, path, motion->skeleton, motion->toClip("again"));
    auto again = db.importClip(*clip);
    QVERIFY(again.ok());
    QVERIFY(again->alreadyPresent);
    QCOMPARE(again->clip, 1ll);
    QCOMPARE(count(db, "clips"), 1);
    QCOMPARE(count(db, "units"), units);
  }

  void segmentationCutsWhereTheBodyIsStill() {
    QTemporaryDir dir;
    Database db = makeDatabase(dir.filePath("m.db"));
    importCapture(db, "BVH/01_03.bvh");
    auto motion = db.clipMotion(1);
    auto units = db.units(1ll);
    QVERIFY(motion.ok() && units.ok());
    QVERIFY(units->size() >= 4);
    const std::vector<float> speed = motiondb::jointSpeed(db.skeleton(), *motion, 0.1f);
    std::vector<float> sorted = speed;
    std::sort(sorted.begin(), sorted.end());
    const float median = sorted[sorted.size() / 2];
    // The units tile the clip, each between the shortest and longest length, and the body moves
    // more slowly at the cuts than it does typically.
    QCOMPARE((*units)[0].first, std::size_t(0));
    QCOMPARE(units->back().last, motion->frameCount() - 1);
    float atCuts = 0;
    for (std::size_t i = 0; i < units->size(); ++i) {
      const auto& u = (*units)[i];
      if (i > 0) QCOMPARE(u.first, (*units)[i - 1].last);
      const float seconds = float(u.last - u.first) / 30.0f;
      QVERIFY2(seconds >= 0.5f - 1e-3f && seconds <= 3.0f + 1e-3f, qPrintable(QString::number(seconds)));
      if (i > 0) atCuts += speed[u.first];
    }
    atCuts /= float(units->size() - 1);
    QVERIFY2(atCuts < median, qPrintable(QString("mean speed at cuts %1, median %2").arg(atCuts).arg(median)));
  }

  void unitsCanBeSplitMergedAndTrimmed() {
    QTemporaryDir dir;
    Database db = makeDatabase(dir.filePath("m.db"));
    importCapture(db, "BVH/01_01.bvh");
    auto before = db.units(1ll);
    const motiondb::UnitRow first = before->front();
    QVERIFY(db.annotate(first.id, "greeting", 0.5f, "test", "", {{"stroke", 0.2f}, {"end", float(first.last - first.first) / 30.0f}}).ok());
    const std::size_t middle = (first.first + first.last) / 2;
    auto created = db.split(first.id, middle);
    QVERIFY2(created.ok(), created.ok() ? "" : created.error().message.c_str());
    auto a = db.unit(first.id), b = db.unit(*created);
    QCOMPARE(a->last, middle);
    QCOMPARE(b->first, middle);
    QCOMPARE(b->last, first.last);
    QVERIFY(!a->phases.count("end"));  // it fell into the second half
    QCOMPARE(a->annotations.size(), std::size_t(1));
    QVERIFY(db.merge(first.id, *created).ok());
    QCOMPARE(db.unit(first.id)->last, first.last);
    QVERIFY(!db.unit(*created).ok());
    QVERIFY(db.trim(first.id, first.first + 2, first.last - 2).ok());
    QCOMPARE(db.unit(first.id)->first, first.first + 2);
    // Not neighbours, outside the clip, not inside the unit: refused, nothing changed.
    QVERIFY(!db.merge(first.id, before->back().id).ok());
    QVERIFY(!db.trim(first.id, 5, 100000).ok());
    QVERIFY(!db.split(first.id, first.first).ok());
    QCOMPARE(db.unit(first.id)->first, first.first + 2);
    auto report = db.check();
    QVERIFY2(report->problems.empty(), report->problems.empty() ? "" : report->problems.front().c_str());
  }

  void annotationNeedsAKnownFunctionAndOrderedSyncPoints() {
    QTemporaryDir dir;
    Database db = makeDatabase(dir.filePath("m.db"));
    importCapture(db, "BVH/01_01.bvh");
    auto unknown = db.annotate(1, "juggling", 1.0f, "test", "");
    QVERIFY(!unknown.ok());
    QVERIFY(unknown.error().message.find("juggling") != std::string::npos);
    QVERIFY(unknown.error().message.find("greeting") != std::string::npos);  // the taxonomy is listed
    QVERIFY(!db.annotate(1, "offer", 1.0f, "test", "", {{"ready", 0.5f}, {"stroke", 0.2f}}).ok());
    QVERIFY(!db.annotate(1, "offer", 1.0f, "test", "", {{"stroke", 100.0f}}).ok());
    QVERIFY(!db.annotate(1, "offer", 1.5f, "test", "").ok());
    QCOMPARE(count(db, "annotations"), 0);  // each refused edit left nothing behind
  }

  void annotatingWithoutSyncPointsEstimatesThem() {
    QTemporaryDir dir;
    Database db = makeDatabase(dir.filePath("m.db"));
    importCapture(db, "BVH/Boxing_Toes.bvh");
    auto units = db.units(1ll);
    const motiondb::UnitRow u = (*units)[units->size() / 2];
    QVERIFY(db.annotate(u.id, "emphasis-beat", 0.8f, "test", "").ok());
    const auto phases = db.unit(u.id)->phases;
    QCOMPARE(phases.size(), std::size_t(7));
    // In order, inside the unit, and the stroke where a hand moves fastest.
    float previous = float(u.first);
    for (const char* sync : body::kSyncPoints) {
      QVERIFY2(phases.count(sync), sync);
      QVERIFY(phases.at(sync) >= previous && phases.at(sync) <= float(u.last));
      previous = phases.at(sync);
    }
    auto motion = db.clipMotion(1);
    const body::Skeleton& skeleton = db.skeleton();
    const auto handSpeed = [&](std::size_t f) {
      const auto a = worldPositions(skeleton, motion->frame(f - 1)), b = worldPositions(skeleton, motion->frame(f));
      float v = 0;
      for (const char* hand : {"hand_left", "hand_right"}) {
        const std::size_t h = *skeleton.find(hand);
        v = std::max(v, glm::length((b[h] - b[0]) - (a[h] - a[0])));
      }
      return v;
    };
    // Marked as estimates, until an annotator gives them.
    QCOMPARE(db.unit(u.id)->estimated.size(), phases.size());
    const std::size_t stroke = std::size_t(phases.at("stroke"));
    const std::size_t margin = (u.last - u.first + 1) / 10;
    for (std::size_t f = u.first + margin + 1; f + margin <= u.last; ++f) QVERIFY(handSpeed(stroke) >= handSpeed(f) - 1e-6f);
    // Given sync points replace the estimates (and must stay in order with those kept).
    QVERIFY(!db.annotate(u.id, "emphasis-beat", 0.8f, "test", "", {{"stroke", 0.0f}}).ok());
    QVERIFY(db.annotate(u.id, "emphasis-beat", 0.8f, "test", "",
                        {{"ready", 0.05f}, {"strokeStart", 0.08f}, {"stroke", 0.1f}, {"strokeEnd", 0.2f}, {"relax", 0.25f}}).ok());
    QCOMPARE(db.unit(u.id)->phases.at("stroke"), float(u.first) + 3.0f);
    QCOMPARE(db.unit(u.id)->estimated, (std::set<std::string>{"start", "end"}));  // the two not given
  }

  void olderSchemaMigrates() {
    QTemporaryDir dir;
    const std::string file = dir.filePath("old.db").toStdString();
    {
      // A version-1 database, as the first release wrote it, with a skeleton and a clip.
      sqlite3* raw = nullptr;
      QCOMPARE(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
      QCOMPARE(sqlite3_exec(raw, motiondb::kSchemaVersion1, nullptr, nullptr, nullptr), SQLITE_OK);
      const std::string setup = "PRAGMA application_id = " + std::to_string(motiondb::kApplicationId) +
                                "; PRAGMA user_version = 1; INSERT INTO settings VALUES ('frame_rate', '30');"
                                "INSERT INTO functions (name, gesture_type) VALUES ('greeting', 'emblem');";
      QCOMPARE(sqlite3_exec(raw, setup.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
      sqlite3_stmt* s = nullptr;
      sqlite3_prepare_v2(raw, "INSERT INTO skeletons (name, joint_count, joints, joint_maps) VALUES ('old', 1, ?1, '<joint-maps/>')", -1, &s, nullptr);
      const char* joints = "pelvis -1 0 1 0 1 0 0 0 0\n";
      sqlite3_bind_text(s, 1, joints, -1, SQLITE_STATIC);
      QCOMPARE(sqlite3_step(s), SQLITE_DONE);
      sqlite3_finalize(s);
      // A clip as version 1 stored it: frames, no features, no checksum; one unit over it.
      body::Clip clip;
      clip.jointCount = 1;
      for (int f = 0; f < 12; ++f) {
        body::JointPose pose;
        pose.translation = glm::vec3(0.0f, 1.0f, 0.02f * float(f));
        clip.poses.push_back(pose);
      }
      const auto frames = motiondb::encodeFrames(*motiondb::decodeSkeleton(joints), clip);
      sqlite3_prepare_v2(raw, "INSERT INTO clips (skeleton_id, name, source, content_hash, frame_rate, frame_count, frames) "
                              "VALUES (1, 'walk', 'walk.bvh', 'abc', 30, 12, ?1)", -1, &s, nullptr);
      sqlite3_bind_blob(s, 1, frames.data(), int(frames.size()), SQLITE_STATIC);
      QCOMPARE(sqlite3_step(s), SQLITE_DONE);
      sqlite3_finalize(s);
      QCOMPARE(sqlite3_exec(raw, "INSERT INTO units (clip_id, first_frame, last_frame, kind) VALUES (1, 0, 11, 'segment')", nullptr,
                            nullptr, nullptr), SQLITE_OK);
      sqlite3_close(raw);
    }
    auto db = Database::open(file);
    QVERIFY2(db.ok(), db.ok() ? "" : db.error().message.c_str());
    QCOMPARE(db->openedAtVersion(), 1);
    QCOMPARE(db->schemaVersion(), motiondb::kSchemaVersion);
    QCOMPARE(db->skeletonName(), std::string("old"));
    QCOMPARE(count(*db, "transitions"), 0);  // the new tables exist
    QCOMPARE(count(*db, "features"), 1);     // computed for the clip version 1 kept
    const auto report = db->check();
    QVERIFY(report.ok());
    QVERIFY2(report->problems.empty(), report->problems.empty() ? "" : report->problems.front().c_str());
    QCOMPARE(db->clipMotion(1)->frameCount(), std::size_t(12));
  }

  void foreignAndCorruptFilesAreRefused() {
    QTemporaryDir dir;
    const auto expectRefused = [](const std::string& file, const char* mentions) {
      const auto before = std::filesystem::exists(file) ? readText(file) : std::string();
      auto db = Database::open(file);
      QVERIFY(!db.ok());
      QVERIFY2(db.error().message.find(file) != std::string::npos, db.error().message.c_str());
      QVERIFY2(db.error().message.find(mentions) != std::string::npos, db.error().message.c_str());
      if (!before.empty()) QVERIFY(readText(file) == before);  // not written into
    };
    const std::string text = dir.filePath("notes.db").toStdString();
    std::ofstream(text) << "this is not a database, it is a shopping list\n";
    expectRefused(text, "not an Avatara motion database");
    // A real SQLite file of some other program.
    const std::string foreign = dir.filePath("foreign.db").toStdString();
    sqlite3* raw = nullptr;
    sqlite3_open(foreign.c_str(), &raw);
    sqlite3_exec(raw, "CREATE TABLE recipes (name TEXT); INSERT INTO recipes VALUES ('soup');", nullptr, nullptr, nullptr);
    sqlite3_close(raw);
    expectRefused(foreign, "not an Avatara motion database");
    // One of ours, from a future version; one truncated mid-file.
    const std::string future = dir.filePath("future.db").toStdString();
    { makeDatabase(QString::fromStdString(future)).connection().execute("PRAGMA user_version = 99").ok(); }
    expectRefused(future, "schema version 99");
    const std::string truncated = dir.filePath("truncated.db").toStdString();
    {
      Database db = makeDatabase(QString::fromStdString(truncated));
      importCapture(db, "BVH/01_01.bvh");
      QVERIFY(db.connection().execute("PRAGMA wal_checkpoint(TRUNCATE)").ok());
    }
    std::filesystem::resize_file(truncated, 4096);
    auto broken = Database::open(truncated);
    if (broken) {
      auto report = broken->check();
      QVERIFY(!report.ok() || !report->problems.empty());
    }
    expectRefused(dir.filePath("missing.db").toStdString(), "no such database");
  }

  // The search is shared out among threads; the graph must not depend on how many. And where
  // two clips repeat each other the distance is flat (zero) along the repeat: that stretch
  // gives one transition each way, not one per frame, nor a number set by rounding.
  void theGraphIsTheSameOnOneThreadAndOnMany() {
    QTemporaryDir dir;
    Database db = makeDatabase(dir.filePath("m.db"));
    importCapture(db, "BVH/01_01.bvh");
    importCapture(db, "BVH/Boxing_Toes.bvh");
    auto rows = db.clips();
    QVERIFY(rows.ok() && rows->size() == 2);
    std::vector<body::Clip> clips;
    for (const auto& row : *rows) clips.push_back(*db.clipMotion(row.id));
    clips.push_back(clips[1]);  // the boxing again
    std::vector<std::vector<float>> features;
    std::vector<motiondb::GraphClip> input;
    for (const auto& clip : clips) features.push_back(motiondb::poseFeatures(db.skeleton(), clip));
    for (std::size_t i = 0; i < clips.size(); ++i) input.push_back({&clips[i], features[i]});
    motiondb::GraphOptions one;
    one.workers = 1;
    motiondb::GraphOptions three = one;
    three.workers = 3;
    const auto a = motiondb::buildTransitionGraph(db.skeleton(), input, one);
    const auto b = motiondb::buildTransitionGraph(db.skeleton(), input, three);
    QVERIFY(a.transitions.size() > 10);
    QCOMPARE(b.transitions.size(), a.transitions.size());
    QCOMPARE(b.distances, a.distances);
    for (std::size_t i = 0; i < a.transitions.size(); ++i) {
      const auto &x = a.transitions[i], &y = b.transitions[i];
      QVERIFY(x.fromClip == y.fromClip && x.fromFrame == y.fromFrame && x.toClip == y.toClip && x.toFrame == y.toFrame);
      QCOMPARE(x.cost, y.cost);
    }
    std::size_t alongTheRepeat = 0;
    for (const auto& t : a.transitions)
      alongTheRepeat += ((t.fromClip == 1 && t.toClip == 2) || (t.fromClip == 2 && t.toClip == 1)) && t.fromFrame == t.toFrame;
    qInfo("%zu transitions; %zu along the repeated clip", a.transitions.size(), alongTheRepeat);
    QCOMPARE(alongTheRepeat, std::size_t(2));
  }

  void storedTransitionsBlendWithoutJumps() {
    QTemporaryDir dir;
    Database db = makeDatabase(dir.filePath("m.db"));
    importGestures(db);
    importCapture(db, "BVH/01_01.bvh");
    importCapture(db, "BVH/Boxing_Toes.bvh");
    motiondb::GraphOptions options;
    auto summary = db.buildGraph(options);
    QVERIFY2(summary.ok(), summary.ok() ? "" : summary.error().message.c_str());
    QVERIFY(summary->transitions > 10);
    QVERIFY(db.check()->problems.empty());

    // Play every stored transition as the splicer does — the outgoing window blended into the
    // aligned incoming one — and compare each frame-to-frame step with the steps of the two
    // clips themselves: a transition may move a joint no faster than the motions it joins do,
    // plus the threshold it was accepted under.
    const body::Skeleton& skeleton = db.skeleton();
    auto statement = db.connection().prepare(
        "SELECT from_clip, from_frame, to_clip, to_frame, blend, align_theta, align_x, align_z, cost FROM transitions");
    std::map<long long, body::Clip> clips;
    std::size_t checked = 0;
    for (;;) {
      auto row = statement->step();
      QVERIFY(row.ok());
      if (!*row) break;
      const long long ca = statement->integer(0), cb = statement->integer(2);
      const std::size_t i = std::size_t(statement->integer(1)), j = std::size_t(statement->integer(3));
      const std::size_t k = std::size_t(statement->integer(4));
      const motion::FloorTransform align{float(statement->real(5)), float(statement->real(6)), float(statement->real(7))};
      QVERIFY(float(statement->real(8)) <= options.threshold);
      for (long long c : {ca, cb})
        if (!clips.count(c)) clips[c] = *db.clipMotion(c);
      const body::Clip &a = clips[ca], &b = clips[cb];
      std::vector<std::vector<glm::vec3>> frames;
      float natural = 0;
      for (std::size_t p = 0; p < k; ++p) {
        std::vector<body::JointPose> incoming(b.frame(j + p).begin(), b.frame(j + p).end()), blended(skeleton.size());
        motion::alignPose(incoming, skeleton, align);
        motion::blendPoses(a.frame(i + p), incoming, smoothstep(float(p) / float(k - 1)), blended);
        frames.push_back(worldPositions(skeleton, blended));
        if (p > 0) {
          natural = std::max(natural, largestStep(worldPositions(skeleton, a.frame(i + p)), worldPositions(skeleton, a.frame(i + p - 1))));
          natural = std::max(natural, largestStep(worldPositions(skeleton, b.frame(j + p)), worldPositions(skeleton, b.frame(j + p - 1))));
        }
      }
      float step = 0;
      for (std::size_t p = 1; p < frames.size(); ++p) step = std::max(step, largestStep(frames[p], frames[p - 1]));
      QVERIFY2(step <= natural + 2 * options.threshold + 0.01f,
               qPrintable(QString("transition %1:%2 → %3:%4 steps %5 m, the clips %6 m").arg(ca).arg(i).arg(cb).arg(j).arg(step).arg(natural)));
      ++checked;
    }
    QCOMPARE(checked, summary->transitions);

    // The editor's view of one unit's edges: every transition leaving or entering its frames,
    // and each played as the editor previews it, without a jump.
    const auto steadiest = [&](const body::Clip& c) {
      float most = 0;
      for (std::size_t f = 1; f < c.frameCount(); ++f)
        most = std::max(most, largestStep(worldPositions(skeleton, c.frame(f)), worldPositions(skeleton, c.frame(f - 1))));
      return most;
    };
    std::size_t previewed = 0;
    const std::vector<motiondb::ClipRow> rows = *db.clips();
    for (const auto& row : rows) {
      auto edges = db.transitionsTouching(row.id, 0, row.frames - 1);
      QVERIFY(edges.ok());
      auto expected = db.connection().prepare("SELECT count(*) FROM transitions WHERE from_clip = ?1 OR to_clip = ?1");
      expected->bind(1, row.id);
      QVERIFY(*expected->step());
      QCOMPARE(qint64(edges->size()), qint64(expected->integer(0)));
      for (std::size_t e = 1; e < edges->size(); ++e) QVERIFY((*edges)[e - 1].cost <= (*edges)[e].cost);
      for (std::size_t e = 0; e < std::min<std::size_t>(edges->size(), 3); ++e) {
        const motiondb::TransitionRow& t = (*edges)[e];
        auto played = db.transitionMotion(t, 15, 15);
        QVERIFY2(played.ok(), played.ok() ? "" : played.error().message.c_str());
        const std::size_t tail = std::min<std::size_t>(15, clips.at(t.toClip).frameCount() - t.toFrame - t.blend);
        QCOMPARE(played->frameCount(), std::min<std::size_t>(15, t.fromFrame) + t.blend + tail);
        const float natural = std::max(steadiest(clips.at(t.fromClip)), steadiest(clips.at(t.toClip)));
        QVERIFY2(steadiest(*played) <= natural + 2 * options.threshold + 0.01f,
                 qPrintable(QString("transition %1 steps %2 m, its clips %3 m").arg(t.id).arg(steadiest(*played)).arg(natural)));
        ++previewed;
      }
    }
    QVERIFY(previewed > 3);
  }

  void splicedStrokesLandOnTheirTimes() {
    QTemporaryDir dir;
    Database db = makeDatabase(dir.filePath("m.db"));
    importGestures(db);
    QVERIFY(db.buildGraph({}).ok());
    auto library = motiondb::DatabaseUnitLibrary::load(db);
    QVERIFY(library.ok());
    const std::vector<motion::GestureRequest> requests = {
        {"greeting", 1, 0.9}, {"offer", 1, 2.45}, {"reprimand", 1, 3.6}, {"emphasis-beat", 1, 4.3}, {"frustration", 1, 6.8}};
    auto spliced = motion::splice(**library, requests);
    QVERIFY2(spliced.ok(), spliced.ok() ? "" : spliced.error().message.c_str());
    QCOMPARE(spliced->units.size(), requests.size());
    const body::Skeleton& skeleton = db.skeleton();
    const float frame = 1.0f / 30.0f;
    // Where, in the spliced motion, is the body in each unit's stroke pose? Find the frame
    // nearest the unit's own stroke frame in joint positions, within a second of the request.
    for (std::size_t r = 0; r < requests.size(); ++r) {
      const motion::SplicedUnit& u = spliced->units[r];
      QCOMPARE(u.function, requests[r].function);
      auto unit = (*library)->motion(u.unit);
      const auto infos = (*library)->unitsFor(u.function);
      const auto info = std::find_if(infos.begin(), infos.end(), [&](const auto& i) { return i.id == u.unit; });
      std::vector<body::JointPose> strokePose(skeleton.size());
      unit->sample(info->phases.stroke * frame, strokePose);
      const auto target = worldPositions(skeleton, strokePose);
      float best = 1e9f;
      double bestTime = -1;
      for (std::size_t f = 0; f < spliced->clip.frameCount(); ++f) {
        const double t = double(f) * frame;
        if (std::abs(t - requests[r].stroke) > 1.0) continue;
        float d = 0;
        const auto here = worldPositions(skeleton, spliced->clip.frame(f));
        for (std::size_t j = 0; j < here.size(); ++j) d += glm::length(here[j] - target[j]);
        if (d < best) best = d, bestTime = t;
      }
      QVERIFY2(std::abs(bestTime - requests[r].stroke) <= frame + 1e-4,
               qPrintable(QString("%1: stroke pose at %2 s, asked %3 s").arg(u.function.c_str()).arg(bestTime).arg(requests[r].stroke)));
    }
    // The motion never jumps: no joint moves faster than the fastest unit it was made of moves
    // it (with the preparations' speed-up allowed), and no frame's step stands out from the
    // steps around it the way a pop would.
    const auto stepsOf = [&](const body::Clip& clip) {
      std::vector<float> steps(clip.frameCount(), 0.0f);
      for (std::size_t f = 1; f < clip.frameCount(); ++f)
        steps[f] = largestStep(worldPositions(skeleton, clip.frame(f)), worldPositions(skeleton, clip.frame(f - 1)));
      return steps;
    };
    float natural = 0;
    for (const motion::SplicedUnit& u : spliced->units)
      for (float s : stepsOf(*(*library)->motion(u.unit))) natural = std::max(natural, s);
    const std::vector<float> steps = stepsOf(spliced->clip);
    for (std::size_t f = 1; f + 1 < steps.size(); ++f) {
      QVERIFY2(steps[f] <= natural * motion::SpliceOptions{}.maxSpeedUp + 0.01f,
               qPrintable(QString("frame %1 moves %2 m, the units at most %3 m").arg(f).arg(steps[f]).arg(natural)));
      QVERIFY2(steps[f] <= 1.5f * std::max(steps[f - 1], steps[f + 1]) + 0.01f,
               qPrintable(QString("frame %1 jumps %2 m between steps of %3 and %4 m").arg(f).arg(steps[f]).arg(steps[f - 1]).arg(steps[f + 1])));
    }
    // It starts and ends at rest.
    auto rest = (*library)->motion((*library)->restUnits().front().id);
    const auto restPositions = worldPositions(skeleton, rest->frame(0));
    QVERIFY(largestStep(worldPositions(skeleton, spliced->clip.frame(0)), restPositions) < 0.02f);
    QVERIFY(largestStep(worldPositions(skeleton, spliced->clip.frame(spliced->clip.frameCount() - 1)), restPositions) < 0.05f);
  }

  void aFunctionWithoutUnitsIsAClearError() {
    QTemporaryDir dir;
    Database db = makeDatabase(dir.filePath("m.db"));
    importGestures(db);
    auto library = motiondb::DatabaseUnitLibrary::load(db);
    const std::vector<motion::GestureRequest> requests = {{"greeting", 1, 1.0}, {"thinking", 1, 2.0}};
    auto spliced = motion::splice(**library, requests);
    QVERIFY(!spliced.ok());
    QVERIFY2(spliced.error().message.find("'thinking'") != std::string::npos, spliced.error().message.c_str());
    QVERIFY2(spliced.error().message.find("greeting") != std::string::npos, spliced.error().message.c_str());
  }

  void killedImportLeavesTheWholeClipOrNone() {
    QTemporaryDir dir;
    const QString db = dir.filePath("m.db");
    { makeDatabase(db); }
    const std::filesystem::path capture = longCapture(dir, 24);
    // Kill the import at different moments after it has begun writing: each time the database
    // must pass its checks and hold the clip whole or not at all.
    int killedBeforeCommit = 0;
    for (int delayMs : {0, 0, 5, 15, 40, 80, 150}) {
      QProcess import;
      import.setProcessChannelMode(QProcess::SeparateChannels);
      import.setReadChannel(QProcess::StandardError);
      import.start(AVATARA_BINARY, {"db", "import", db, QString::fromStdString(capture.string())});
      QVERIFY(import.waitForStarted());
      QByteArray err;
      while (!err.contains("import: writing") && import.state() == QProcess::Running) {
        import.waitForReadyRead(50);
        err += import.readAllStandardError();
      }
      if (delayMs) QThread::msleep(delayMs);
      import.kill();  // SIGKILL: no handler, no cleanup
      import.waitForFinished();
      auto opened = Database::open(db.toStdString());
      QVERIFY2(opened.ok(), opened.ok() ? "" : opened.error().message.c_str());
      auto report = opened->check();
      QVERIFY(report.ok());
      QVERIFY2(report->problems.empty(), report->problems.empty() ? "" : report->problems.front().c_str());
      const long long clips = count(*opened, "clips");
      QVERIFY(clips == 0 || clips == 1);
      if (clips == 0) {
        ++killedBeforeCommit;
        QCOMPARE(count(*opened, "units"), 0);
        QCOMPARE(count(*opened, "features"), 0);
      } else {
        auto units = opened->units(1ll);
        QCOMPARE(units->back().last + 1, opened->clips()->front().frames);
        QCOMPARE(count(*opened, "features"), 1);
        // Start again from an empty database for the next kill.
        QVERIFY(opened->connection().execute("DELETE FROM clips").ok());
      }
    }
    QVERIFY2(killedBeforeCommit > 0, "no kill landed inside the import's transaction");
  }

  void twoAnnotatorsAtOnceLoseNothing() {
    QTemporaryDir dir;
    const QString file = dir.filePath("m.db");
    {
      Database db = makeDatabase(file);
      importGestures(db);
    }
    const long long before = count(*Database::open(file.toStdString()), "annotations");
    // Two shells, each running the annotate command twelve times on the same unit.
    const QString script = QString("for i in $(seq 12); do \"%1\" db annotate \"%2\" --unit 1 --function emphasis-beat "
                                   "--annotator %3 --note n$i >/dev/null || exit 1; done")
                               .arg(AVATARA_BINARY, file);
    QProcess a, b;
    a.start("sh", {"-c", script.arg("alice")});
    b.start("sh", {"-c", script.arg("bob")});
    QVERIFY(a.waitForFinished(120000) && b.waitForFinished(120000));
    QCOMPARE(a.exitCode(), 0);
    QCOMPARE(b.exitCode(), 0);
    auto db = Database::open(file.toStdString());
    QCOMPARE(count(*db, "annotations"), before + 24);
    auto unit = db->unit(1);
    const auto by = [&](const char* who) {
      return std::count_if(unit->annotations.begin(), unit->annotations.end(), [&](const auto& x) { return x.annotator == who; });
    };
    QCOMPARE(by("alice"), 12l);
    QCOMPARE(by("bob"), 12l);
  }

  void commandLineSpeaksJsonAndRefusesBadFiles() {
    QTemporaryDir dir;
    const QString db = dir.filePath("cli.db");
    auto run = test::runAvatara({"db", "init", db, "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    run = test::runAvatara({"db", "import", db, QString::fromStdString(test::sourcePath("samples/motions/wave.xml")),
                            QString::fromStdString(test::sourcePath("samples/motions/rest.xml")), "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    run = test::runAvatara({"db", "query", db, "--function", "greeting", "--json"});
    QCOMPARE(run.code, 0);
    const QJsonObject query = QJsonDocument::fromJson(run.out).object();
    QCOMPARE(query["units"].toArray().size(), 1);
    QVERIFY(query["units"].toArray()[0].toObject()["phases"].toObject().contains("stroke"));
    // A function outside the taxonomy is an error that lists it, not "no unit performs it".
    run = test::runAvatara({"db", "query", db, "--function", "greet"});
    QCOMPARE(run.code, 1);
    QVERIFY2(run.err.contains("'greet' is not a communicative function") && run.err.contains("greeting"), run.err.constData());
    const QString bvh = dir.filePath("seq.bvh");
    run = test::runAvatara({"db", "splice", db, "--request", "greeting@1.5", "--out", bvh, "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    QCOMPARE(QJsonDocument::fromJson(run.out).object()["units"].toArray()[0].toObject()["stroke"].toDouble(), 1.5);
    QVERIFY(body::readBvh(bvh.toStdString()).ok());
    run = test::runAvatara({"db", "splice", db, "--request", "offer@1"});
    QCOMPARE(run.code, 1);
    QVERIFY(run.err.contains("'offer'"));
    run = test::runAvatara({"db", "check", db, "--json"});
    QCOMPARE(run.code, 0);
    QVERIFY(QJsonDocument::fromJson(run.out).object()["ok"].toBool());
    // A picture is not a database.
    run = test::runAvatara({"db", "list", QString::fromStdString(test::sourcePath("docs/images/face.png"))});
    QCOMPARE(run.code, 1);
    QVERIFY(run.err.contains("face.png") && run.err.contains("not an Avatara motion database"));
    run = test::runAvatara({"db", "annotate", db, "--unit", "1"});
    QCOMPARE(run.code, 2);
  }
};

QTEST_GUILESS_MAIN(TestMotionDb)
#include "test_motiondb.moc"
