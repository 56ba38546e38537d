// The typed schedule and its XML form: the control protocol written and read back gives the
// same schedule; a hostile or broken protocol (NaN, 1e308, an end before its start, a viseme
// outside Table 1, an unknown version) is refused naming its file, line and element; streamed
// sentences are appended shifted; the command shapes the compile stage and the player share.
#include <QtTest>

#include <fstream>

#include "runtime/core/xml_file.h"
#include "runtime/pipeline/control_protocol.h"
#include "runtime/pipeline/schedule.h"

using namespace avatara;

namespace {

pipeline::Schedule example() {
  pipeline::Schedule s;
  s.duration = 2.6700000000000004;
  s.audioOffset = 0.05;
  s.words = {{"Hello", 0.0, 0.567}, {"there", 0.567, 1.1}};
  s.visemes = {{5, 0.011, 0.062, "h"}, {14, 0.062, 0.2, "@"}, {20, 1.1, 2.67, ""}};
  s.expressions = {pipeline::expressionOver("joy", 0.6f, 0.5, 1.1)};
  s.gestures = {pipeline::gestureStrokingAt("greeting", 0.0, 0.8f)};
  s.head = {pipeline::headMovementAt("shake", 0.78)};
  s.gaze = {{"addressee", 0.0, 0.0, 1.1, 1.0f}};
  return s;
}

Result<pipeline::Schedule> readText(const std::string& text) {
  AVATARA_TRY(xml, XmlFile::parse(text, "protocol.xml"));
  return pipeline::readControlProtocol(xml);
}

}  // namespace

class TestSchedule : public QObject {
  Q_OBJECT

 private slots:
  void roundTripsExactly() {
    const pipeline::Schedule s = example();
    QTemporaryDir dir;
    const std::string file = dir.filePath("s.xml").toStdString();
    QVERIFY(pipeline::saveControlProtocol(s, file).ok());
    auto back = pipeline::loadControlProtocol(file);
    QVERIFY2(back.ok(), back.ok() ? "" : back.error().message.c_str());
    QCOMPARE(back->duration, s.duration);
    QCOMPARE(back->audioOffset, s.audioOffset);
    QCOMPARE(back->words.size(), s.words.size());
    QCOMPARE(back->words[1].start, s.words[1].start);
    QCOMPARE(back->visemes.size(), s.visemes.size());
    QCOMPARE(back->visemes[1].viseme, 14);
    QCOMPARE(back->visemes[1].phonemes, std::string("@"));
    QCOMPARE(back->expressions[0].relax, s.expressions[0].relax);
    QCOMPARE(back->expressions[0].intensity, 0.6f);
    QCOMPARE(back->gestures[0].intensity, 0.8f);
    QCOMPARE(back->head[0].kind, std::string("shake"));
    QCOMPARE(back->gaze[0].end, 1.1);
  }

  void hostileValuesAreRefusedWithFileAndLine() {
    struct Case {
      const char* element;
      const char* expected;
    };
    const Case cases[] = {
        {R"(<expression name="joy" intensity="nan" approach="0" peak="0.1" relax="1" end="1.3"/>)", "'intensity' must be a number"},
        {R"(<expression name="joy" intensity="1e308" approach="0" peak="0.1" relax="1" end="1.3"/>)", "'intensity' must be a number"},
        {R"(<expression name="joy" approach="0" peak="0.1" relax="1" end="inf"/>)", "'end' must be a number"},
        {R"(<expression name="joy" approach="0" peak="2" relax="1" end="3"/>)", "the hold ends before it starts"},
        {R"(<viseme id="21" start="0" end="0.1"/>)", "'id' must be a number in 1..20"},
        {R"(<viseme id="3" start="0.2" end="0.1"/>)", "the viseme ends before it starts"},
        {R"(<viseme id="3" start="0.2"/>)", "needs attribute 'end'"},
        {R"(<gesture function="greeting" start="0" stroke="1e308" end="1"/>)", "'stroke' must be a number"},
        {R"(<gesture start="0" stroke="0.5" end="1"/>)", "needs attribute 'function'"},
        {R"(<head action="nod" start="1" end="0.5"/>)", "the movement ends before it starts"},
        {R"(<word text="hi" start="x" end="1"/>)", "'start' must be a number"},
    };
    for (const Case& c : cases) {
      const std::string text = std::string("<control-protocol version=\"1\" duration=\"3\">\n  <word text=\"ok\" start=\"0\" end=\"1\"/>\n  ") +
                               c.element + "\n</control-protocol>\n";
      auto read = readText(text);
      QVERIFY2(!read.ok(), c.element);
      const std::string& m = read.error().message;
      QVERIFY2(m.rfind("protocol.xml:3:", 0) == 0, m.c_str());
      QVERIFY2(m.find(c.expected) != std::string::npos, m.c_str());
    }
  }

  void unknownVersionsAndRootsAreRefused() {
    auto v2 = readText("<control-protocol version=\"2\"/>");
    QVERIFY(!v2.ok());
    QVERIFY2(v2.error().message.find("version '2' is not supported") != std::string::npos, v2.error().message.c_str());
    auto other = readText("<script version=\"1\"/>");
    QVERIFY(!other.ok());
    QVERIFY(other.error().message.find("<control-protocol>") != std::string::npos);
    auto duration = readText("<control-protocol version=\"1\" duration=\"nan\"/>");
    QVERIFY(!duration.ok());
  }

  void newElementsWithinAVersionAreSkipped() {
    auto read = readText("<control-protocol version=\"1\" duration=\"1\"><blink start=\"0.3\"/><word text=\"a\" start=\"0\" end=\"1\"/></control-protocol>");
    QVERIFY2(read.ok(), read.ok() ? "" : read.error().message.c_str());
    QCOMPARE(read->words.size(), std::size_t(1));
  }

  void sentencesAppendShifted() {
    pipeline::Schedule all;
    const pipeline::Schedule one = example();
    all.append(one, 0.0);
    all.append(one, one.duration);
    QCOMPARE(all.words.size(), 2 * one.words.size());
    QCOMPARE(all.words[2].start, one.duration + one.words[0].start);
    QCOMPARE(all.expressions[1].peak, one.duration + one.expressions[0].peak);
    QCOMPARE(all.gestures[1].stroke, one.duration + one.gestures[0].stroke);
    QCOMPARE(all.duration, 2 * one.duration);
  }

  void expressionEnvelopeIsTheOneThePlayerEvaluates() {
    // Approach 0.25 s before the first word, full 0.1 s into it, hold to the last word's end,
    // relax over 0.35 s.
    const auto e = pipeline::expressionOver("joy", 0.8f, 1.0, 2.0);
    QCOMPARE(e.approach, 0.75);
    QCOMPARE(e.peak, 1.1);
    QCOMPARE(e.relax, 2.0);
    QCOMPARE(e.end, 2.35);
    QCOMPARE(e.weightAt(0.7), 0.0f);
    QCOMPARE(e.weightAt(1.5), 0.8f);
    QVERIFY(e.weightAt(0.9) > 0.0f && e.weightAt(0.9) < 0.8f);
    QCOMPARE(e.weightAt(2.4), 0.0f);
    // A word too short to hold on: relax waits for the peak.
    const auto brief = pipeline::expressionOver("joy", 1.0f, 1.0, 1.02);
    QVERIFY(brief.relax >= brief.peak);
  }
};

QTEST_APPLESS_MAIN(TestSchedule)
#include "test_schedule.moc"
