// BML as other realizers write it: the timing solver on its own (absolute times, chains of
// references, shapes stretched between given points, orders, conflicts named), then a corpus of
// files we wrote in the styles of AsapRealizer, Greta, SmartBody/NVBG and pre-1.0 BML, through
// the real pipeline and voice. Every behaviour with an id in the corpus either lands where its
// file puts it (within a frame) or is named by a warning; --strict fails on the warnings.
#include <QtTest>

#include <fstream>
#include <set>

#include "fixtures/sample_files.h"
#include "cli_support.h"
#include "motiondb/schema.h"
#include "plugins/espeak/espeak_engine.h"
#include "runtime/core/xml_file.h"
#include "runtime/face/face_knowledge.h"
#include "runtime/pipeline/bml_timing.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/pipeline/stages.h"
#include "test_support.h"

using namespace avatara;
using pipeline::bml::TimingConstraint;

namespace {

constexpr double kFrame = 1.0 / 30.0;

pipeline::bml::TimedBehaviour gesture(std::string id) {
  pipeline::bml::TimedBehaviour b;
  b.id = std::move(id);
  b.where = b.id + ".bml:1:1";
  b.shape = {-0.6, -0.2, -0.1, 0.0, 0.1, 0.3, 0.8};
  return b;
}

TimingConstraint at(std::size_t behaviour, const char* point, double time, const char* where = "t") {
  TimingConstraint c;
  c.point = {behaviour, point};
  c.time = time;
  c.where = where;
  return c;
}

TimingConstraint tied(std::size_t behaviour, const char* point, std::size_t other, const char* otherPoint, double offset,
                      TimingConstraint::Kind kind = TimingConstraint::Kind::Equal) {
  TimingConstraint c;
  c.kind = kind;
  c.point = {behaviour, point};
  c.reference = {other, otherPoint};
  c.offset = offset;
  c.where = "tie";
  return c;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

class TestBml : public QObject {
  Q_OBJECT

  std::unique_ptr<plugins::EspeakEngine> engine_;
  std::unique_ptr<pipeline::Pipeline> pipeline_;

 private slots:
  void initTestCase() {
    auto engine = plugins::EspeakEngine::create();
    QVERIFY(engine.ok());
    engine_ = std::move(engine).value();
    pipeline::StageContext context = test::sampleStageContext(engine_.get());
    const std::string face = test::sourcePath("samples/avatars/makehuman/face/");
    auto knowledge = face::loadFaceKnowledge(face + "action_units.xml", face + "expressions.xml", face + "visemes.xml");
    QVERIFY(knowledge.ok());
    for (const auto& e : knowledge->expressions) context.expressions.push_back(e.name);
    context.gestureFunctions = motiondb::seededFunctionNames();
    auto p = pipeline::Pipeline::standard(pipeline::StageRegistry::withBuiltins(), context);
    QVERIFY(p.ok());
    pipeline_ = std::move(p).value();
  }

  // --- the solver alone ---

  void referencesChainFromAnAbsoluteTime() {
    pipeline::bml::TimingProblem problem;
    problem.behaviours = {gesture("g1"), gesture("g2")};
    problem.constraints = {at(0, "stroke", 1.0), tied(1, "start", 0, "end", 0.2)};
    auto times = pipeline::bml::solveTiming(problem);
    QVERIFY(times.ok());
    QCOMPARE((*times)[0].at("start"), 0.4);
    QVERIFY(std::abs((*times)[1].at("start") - 2.0) < 1e-9);  // g1 ends at 1.8
    QVERIFY(std::abs((*times)[1].at("stroke") - 2.6) < 1e-9);  // g2's shape from its start
  }

  void aShapeStretchesBetweenGivenPoints() {
    pipeline::bml::TimingProblem problem;
    problem.behaviours = {gesture("g1")};
    problem.constraints = {at(0, "start", 0.0), at(0, "end", 2.8)};  // twice the shape's 1.4 s
    auto times = pipeline::bml::solveTiming(problem);
    QVERIFY(times.ok());
    QVERIFY(std::abs((*times)[0].at("stroke") - 1.2) < 1e-9);
  }

  void conflictingConstraintsAreNamed() {
    pipeline::bml::TimingProblem problem;
    problem.behaviours = {gesture("g1")};
    problem.constraints = {at(0, "stroke", 1.0, "a.bml:3:5: stroke=\"1.0\""), at(0, "stroke", 2.0, "a.bml:4:5: stroke=\"2.0\"")};
    auto times = pipeline::bml::solveTiming(problem);
    QVERIFY(!times.ok());
    QVERIFY2(times.error().message.find("a.bml:3:5") != std::string::npos, times.error().message.c_str());
    QVERIFY(times.error().message.find("a.bml:4:5") != std::string::npos);
    // Through a chain: g2's start tied to g1's stroke, and both given other times.
    problem.behaviours.push_back(gesture("g2"));
    problem.constraints = {at(0, "stroke", 1.0), tied(1, "start", 0, "stroke", 0.0), at(1, "start", 1.5, "b.bml:9:1")};
    auto chained = pipeline::bml::solveTiming(problem);
    QVERIFY(!chained.ok());
    QVERIFY2(chained.error().message.find("b.bml:9:1") != std::string::npos, chained.error().message.c_str());
  }

  void syncPointsOutOfOrderAreAnError() {
    pipeline::bml::TimingProblem problem;
    problem.behaviours = {gesture("g1")};
    problem.constraints = {at(0, "start", 2.0), at(0, "end", 1.0)};
    auto times = pipeline::bml::solveTiming(problem);
    QVERIFY(!times.ok());
    QVERIFY2(times.error().message.find("g1:end") != std::string::npos, times.error().message.c_str());
  }

  void ordersPlaceOpenPointsAndCatchViolations() {
    pipeline::bml::TimedBehaviour speech;
    speech.id = "s1";
    speech.rigid = std::map<std::string, double>{{"start", 0.1}, {"end", 1.6}};
    pipeline::bml::TimingProblem problem;
    problem.behaviours = {speech, gesture("g1")};
    problem.constraints = {tied(1, "start", 0, "end", 0.0, TimingConstraint::Kind::After)};
    auto times = pipeline::bml::solveTiming(problem);
    QVERIFY(times.ok());
    QCOMPARE((*times)[0].at("start"), 0.0);  // speech left open starts with the block
    QVERIFY(std::abs((*times)[1].at("start") - 1.5) < 1e-9);  // the earliest the order allows
    problem.constraints.push_back(at(1, "start", 0.5, "late.bml:2:3"));
    auto violated = pipeline::bml::solveTiming(problem);
    QVERIFY(!violated.ok());
    QVERIFY2(violated.error().message.find("no earlier than") != std::string::npos, violated.error().message.c_str());
  }

  void openSpeechFollowsTheSpeechBefore() {
    pipeline::bml::TimedBehaviour s1, s2;
    s1.id = "s1", s2.id = "s2";
    s1.rigid = std::map<std::string, double>{{"start", 0.0}, {"end", 1.2}};
    s2.rigid = std::map<std::string, double>{{"start", 0.0}, {"end", 0.8}};
    pipeline::bml::TimingProblem problem;
    problem.behaviours = {s1, s2};
    auto times = pipeline::bml::solveTiming(problem, 3.0);
    QVERIFY(times.ok());
    QCOMPARE((*times)[0].at("start"), 3.0);  // the block's own start
    QCOMPARE((*times)[1].at("start"), 4.2);
  }

  // --- the corpus, through the pipeline ---

  void corpusLandsOrWarns() {
    auto expectations = XmlFile::load(test::sourcePath("tests/data/bml/expected.xml"));
    QVERIFY(expectations.ok());
    std::size_t files = 0, landed = 0, warned = 0;
    for (pugi::xml_node file : expectations->root().children("file")) {
      const std::string name = file.attribute("name").value();
      auto job = pipeline_->submit(pipeline::scriptJob(slurp(test::sourcePath("tests/data/bml/" + name)), name)).get();
      QVERIFY2(job.ok(), (name + ": " + (job.ok() ? "" : job.error().message)).c_str());
      ++files;
      const pipeline::Schedule& s = *job->schedule;
      const pugi::xml_node performance = job->tree->child("performance");
      auto node = [&](const std::string& id) {
        for (pugi::xml_node n : performance.children())
          if (id == n.attribute("bml-id").value()) return n;
        return pugi::xml_node();
      };
      auto wordTime = [&](const std::string& text, bool end) -> std::optional<double> {
        for (const auto& w : s.words)
          if (w.text == text) return end ? w.end : w.start;
        return std::nullopt;
      };
      auto blockEnd = [&](const std::string& block) {
        double e = 0;
        for (pugi::xml_node n : performance.children()) {
          if (block != n.attribute("block").value()) continue;
          if (std::string_view(n.name()) == "utterance") e = std::max(e, n.attribute("end").as_double());
          else if (n.child("solved")) e = std::max(e, n.child("solved").attribute("end").as_double());
        }
        return e;
      };
      auto solved = [&](const std::string& id, const std::string& point) -> std::optional<double> {
        pugi::xml_node n = node(id);
        if (!n) return std::nullopt;
        if (std::string_view(n.name()) == "utterance") {
          const pugi::xml_node first = n.child("word");
          return first ? std::optional<double>(first.attribute("start").as_double()) : std::nullopt;
        }
        if (!n.child("solved")) return std::nullopt;
        return n.child("solved").attribute(point.c_str()).as_double();
      };
      // The schedule's commands that a behaviour's point became.
      auto scheduled = [&](const std::string& type, const std::string& point) {
        std::vector<double> out;
        if (type == "expression")
          for (const auto& e : s.expressions)
            out.push_back(point == "start" ? e.approach : point == "ready" ? e.peak : point == "relax" ? e.relax : e.end);
        auto movements = [&](const std::vector<pipeline::ScheduledMovement>& list) {
          for (const auto& m : list) out.push_back(point == "start" ? m.start : point == "end" ? m.end : m.stroke);
        };
        if (type == "gesture") movements(s.gestures);
        if (type == "head") movements(s.head);
        if (type == "gaze") movements(s.gaze);
        return out;
      };
      std::set<std::string> covered;
      for (pugi::xml_node e : file.children()) {
        const std::string kind = e.name(), id = e.attribute("id").value();
        const std::string context = name + ": " + id + " " + e.attribute("point").value();
        covered.insert(id);
        if (kind == "warns") {
          const std::string text = e.attribute("text").value();
          const std::string named = id.empty() ? "<" + std::string(e.attribute("element").value()) : "id=\"" + id + "\"";
          bool found = false;
          for (const auto& w : job->warnings) found = found || (w.find(named) != std::string::npos && w.find(text) != std::string::npos);
          QVERIFY2(found, (context + ": no warning names it with '" + text + "'").c_str());
          ++warned;
        } else if (kind == "dropped") {
          QVERIFY2(node(id).attribute("dropped").as_bool(), context.c_str());
          ++landed;
        } else if (kind == "speech") {
          auto first = solved(id, "start");
          QVERIFY2(first && std::abs(*first - e.attribute("start").as_double()) < kFrame, context.c_str());
          ++landed;
        } else if (kind == "lands") {
          std::optional<double> expected;
          if (e.attribute("time")) expected = e.attribute("time").as_double();
          if (e.attribute("word")) expected = wordTime(e.attribute("word").value(), std::string_view(e.attribute("edge").value()) == "end");
          if (e.attribute("of")) {
            const std::string of = e.attribute("of").value();
            const std::string target = of.substr(0, of.find(':')), point = of.substr(of.find(':') + 1);
            expected = node(target) ? solved(target, point) : std::optional<double>(blockEnd(target));
          }
          QVERIFY2(expected.has_value(), (context + ": the expectation names nothing in the performance").c_str());
          *expected += e.attribute("offset").as_double();
          const pugi::xml_node n = node(id);
          QVERIFY2(n, (context + ": not in the performance").c_str());
          const std::string point = e.attribute("point").value();
          const auto got = solved(id, point);
          QVERIFY2(got && std::abs(*got - *expected) < kFrame,
                   (context + ": solved at " + std::to_string(got.value_or(-1)) + ", expected " + std::to_string(*expected)).c_str());
          if (std::string_view(n.name()) == "utterance" || std::string_view(n.attribute("type").value()) == "interrupt") continue;
          // And the player is told that time.
          const auto commands = scheduled(n.attribute("type").value(), point);
          QVERIFY2(std::any_of(commands.begin(), commands.end(), [&](double t) { return std::abs(t - *expected) < kFrame; }),
                   (context + ": no " + n.attribute("type").value() + " command at " + std::to_string(*expected)).c_str());
          ++landed;
        }
      }
      // Every behaviour of the file is accounted for.
      auto source = XmlFile::load(test::sourcePath("tests/data/bml/" + name));
      QVERIFY(source.ok());
      for (pugi::xpath_node x : source->root().select_nodes("//*[@id]")) {
        const std::string id = x.node().attribute("id").value();
        const std::string_view element = x.node().name();
        if (element == "bml" || element == "sync" || element == "tm" || element == "constraint" || element == "participant") continue;
        QVERIFY2(covered.count(id), (name + ": behaviour '" + id + "' is neither expected to land nor to warn").c_str());
      }
    }
    qInfo("%zu files: %zu sync points landed where their files put them, %zu warnings as expected", files, landed, warned);
    for (pugi::xml_node e : expectations->root().children("error")) {
      const std::string name = e.attribute("name").value();
      auto job = pipeline_->submit(pipeline::scriptJob(slurp(test::sourcePath("tests/data/bml/" + name)), name)).get();
      QVERIFY2(!job.ok(), name.c_str());
      QVERIFY2(job.error().message.find(e.attribute("text").value()) != std::string::npos, job.error().message.c_str());
      QVERIFY2(job.error().message.find(name) != std::string::npos, job.error().message.c_str());
    }
  }

  void speechStartMovesItsAudio() {
    // The same words, once at 0 and once from 2 s: the audio gains 2 s of silence in front.
    auto speak = [&](const char* start) {
      return pipeline_->submit(pipeline::scriptJob(std::string("<bml id=\"b\"><speech id=\"s1\"") + start +
                                                       "><text>Hello there.</text></speech></bml>",
                                                   "start.bml")).get();
    };
    auto now = speak(""), later = speak(" start=\"2\"");
    QVERIFY(now.ok() && later.ok());
    const double shift = later->schedule->words.front().start - now->schedule->words.front().start;
    QVERIFY2(std::abs(later->schedule->words.front().start - 2.0) < 1e-3, std::to_string(later->schedule->words.front().start).c_str());
    QVERIFY(std::abs(later->audio->duration() - now->audio->duration() - shift) < 0.01);
    // Nothing but silence before the speech.
    const std::size_t before = std::size_t((later->schedule->words.front().start - 0.05) * later->audio->sampleRate);
    int loudest = 0;
    for (std::size_t i = 0; i < before; ++i) loudest = std::max(loudest, std::abs(int(later->audio->samples[i])));
    QCOMPARE(loudest, 0);
    QVERIFY(!later->schedule->visemes.empty());
    QVERIFY(later->schedule->visemes.front().start >= 1.9);
  }

  void strictFailsOnWhatIsNotRealised() {
    const QStringList base = {"schedule", "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--script",
                              QString::fromStdString(test::sourcePath("tests/data/bml/unrealised.bml"))};
    auto loose = test::runAvatara(base);
    QCOMPARE(loose.code, 0);
    QVERIFY(loose.err.contains("postureShift"));
    auto strict = test::runAvatara(base + QStringList{"--strict"});
    QVERIFY(strict.code != 0);
    QVERIFY2(strict.err.contains("--strict"), strict.err.constData());
    QVERIFY(strict.err.contains("unrealised.bml:8:"));  // the postureShift's line
    QVERIFY(strict.out.isEmpty());  // no control protocol half-made
    // A file with nothing left out passes strictly.
    auto clean = test::runAvatara({"schedule", "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--script",
                                   QString::fromStdString(test::sourcePath("tests/data/bml/mindmakers_pre10.bml")), "--strict"});
    QVERIFY2(clean.code == 0, clean.err.constData());
  }
};

QTEST_GUILESS_MAIN(TestBml)
#include "test_bml.moc"
