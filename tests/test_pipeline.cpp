// The pipeline of XML transducers with the real TTS: scripts and BML become control protocols,
// strokes land on their words, rules add behaviours, errors and unknown tags are reported with
// line and column, several scripts at once give what one at a time gives, and a user's stage
// can be put into the chain by configuration.
#include <QtTest>

#include <fstream>
#include <sstream>

#include "plugins/espeak/espeak_engine.h"
#include "runtime/core/xml_file.h"
#include "runtime/pipeline/control_protocol.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/player/schedule_player.h"
#include "runtime/pipeline/stages.h"
#include "runtime/pipeline/streaming.h"
#include "fixtures/sample_files.h"
#include "test_support.h"

using namespace avatara;

namespace {

// A user filter stage, as a plugin would register one: drops every gesture.
class NoGestures final : public pipeline::PipelineStage {
 public:
  const std::string& name() const override { return name_; }
  Status process(pipeline::Job& job) override {
    for (pugi::xml_node u : job.tree->child("performance").children("utterance"))
      while (pugi::xml_node g = u.find_child_by_attribute("behaviour", "type", "gesture")) u.remove_child(g);
    return success();
  }

 private:
  std::string name_ = "no-gestures";
};

}  // namespace

class TestPipeline : public QObject {
  Q_OBJECT

  std::unique_ptr<plugins::EspeakEngine> engine_;
  pipeline::StageContext context_;
  std::unique_ptr<pipeline::Pipeline> pipeline_;

  Result<pipeline::Job> run(pipeline::Job job) { return pipeline_->submit(std::move(job)).get(); }

  pipeline::Schedule scheduleOf(const pipeline::Job& job) {
    if (!job.schedule) qFatal("the job has no schedule");
    return *job.schedule;
  }

 private slots:
  void initTestCase() {
    auto engine = plugins::EspeakEngine::create();
    QVERIFY(engine.ok());
    engine_ = std::move(engine).value();
    context_ = test::sampleStageContext(engine_.get());
    auto p = pipeline::Pipeline::standard(pipeline::StageRegistry::withBuiltins(), context_);
    QVERIFY2(p.ok(), p.ok() ? "" : p.error().message.c_str());
    pipeline_ = std::move(p).value();
    QCOMPARE(pipeline_->stageCount(), std::size_t(5));
  }

  void strokesLandOnTheirWords() {
    auto job = run(pipeline::scriptJob(R"(<script version="1"><sentence>Please take <gesture function="offer">this</gesture> form and <head action="nod"/>sign it.</sentence></script>)",
                                       "offer.xml"));
    QVERIFY2(job.ok(), job.ok() ? "" : job.error().message.c_str());
    const auto s = scheduleOf(*job);
    auto word = [&](const std::string& text) {
      for (const auto& w : s.words)
        if (w.text == text) return w;
      qFatal("no word %s", text.c_str());
    };
    bool offer = false;
    for (const auto& g : s.gestures)
      if (g.kind == "offer") {
        offer = true;
        QCOMPARE(g.stroke, word("this").start);
        QVERIFY(g.start < g.stroke && g.stroke < g.end);
      }
    QVERIFY(offer);
    QCOMPARE(s.head.size(), std::size_t(1));
    QCOMPARE(s.head[0].start, word("sign").start);
    // Words come in order, within the speech, and visemes cover it.
    for (std::size_t i = 1; i < s.words.size(); ++i) QVERIFY(s.words[i].start >= s.words[i - 1].start);
    QVERIFY(s.words.back().end <= s.duration + 1e-9);
    QVERIFY(s.visemes.size() > 10);
    QVERIFY(job->audio && job->audio->duration() > 1.0);
  }

  void rulesAddBehavioursToUntaggedWords() {
    auto job = run(pipeline::textJob("Hello! No, I do not know. Is it here?", "en"));
    QVERIFY(job.ok());
    const auto s = scheduleOf(*job);
    auto has = [](const auto& list, const std::string& kind) {
      return std::any_of(list.begin(), list.end(), [&](const auto& m) { return m.kind == kind; });
    };
    QVERIFY(has(s.gestures, "greeting"));
    QVERIFY(has(s.head, "shake"));
    QVERIFY(has(s.gestures, "point-self"));
    // The question raises the brows on its last word.
    bool brows = false;
    for (const auto& e : s.expressions) brows = brows || (e.name == "interest" && e.peak > s.words.back().start - 0.3);
    QVERIFY(brows);
  }

  void bmlIsAccepted() {
    std::ifstream in(test::sourcePath("samples/scripts/greeting.bml"));
    auto job = run(pipeline::scriptJob(std::string(std::istreambuf_iterator<char>(in), {}), "greeting.bml"));
    QVERIFY2(job.ok(), job.ok() ? "" : job.error().message.c_str());
    const auto s = scheduleOf(*job);
    QCOMPARE(s.expressions.front().name, std::string("joy"));
    // faceLexeme start="s1:w1" is the word after <sync id="w1"/>: "morning"; BML's start is
    // where the expression begins.
    QVERIFY(std::abs(s.expressions.front().approach - s.words[1].start) < 1e-6);
    QVERIFY(std::abs(s.expressions.front().end - s.words.back().end) < 1e-6);  // end="s1:end"
    QCOMPARE(s.head.size(), std::size_t(1));
    QCOMPARE(s.head[0].start, s.words[4].start);  // "meet", after <sync id="w2"/>
    QCOMPARE(s.gaze.size(), std::size_t(1));
  }

  void badXmlNamesLineAndColumn() {
    auto job = run(pipeline::scriptJob("<script version=\"1\">\n  <sentence>Hello <emphasis>there</sentence>\n</script>\n", "bad.xml"));
    QVERIFY(!job.ok());
    QVERIFY2(job.error().message.find("bad.xml:2:") != std::string::npos, job.error().message.c_str());
    QVERIFY(job.error().message.find("malformed XML") != std::string::npos);
  }

  void unknownTagsAreReportedAndSkipped() {
    auto job = run(pipeline::scriptJob("<script version=\"1\">\n <sentence>Hello <sparkle>bright</sparkle> world.</sentence>\n</script>", "tags.xml"));
    QVERIFY(job.ok());
    QCOMPARE(job->warnings.size(), std::size_t(1));
    QVERIFY2(job->warnings[0].rfind("tags.xml:2:", 0) == 0, job->warnings[0].c_str());
    QVERIFY(job->warnings[0].find("<sparkle>") != std::string::npos);
    const auto s = scheduleOf(*job);
    QCOMPARE(s.words.size(), std::size_t(3));  // its word is still spoken
  }

  void chineseCharactersAreReadAsPinyin() {
    // 爸爸 and 妈妈 are read as words (the second syllable in the neutral tone), each word
    // keeping its characters, and the schedule has the lip closures and length of the pinyin
    // written out.
    auto hanzi = run(pipeline::textJob("爸爸妈妈，你好！", "zh"));
    auto pinyin = run(pipeline::textJob("ba4 ba5 ma1 ma5, ni3 hao3!", "zh"));
    QVERIFY2(hanzi.ok(), hanzi.ok() ? "" : hanzi.error().message.c_str());
    QVERIFY(hanzi->warnings.empty());
    const auto a = scheduleOf(*hanzi), b = scheduleOf(*pinyin);
    std::vector<std::string> words;
    for (const auto& w : a.words) words.push_back(w.text);
    QCOMPARE(words, (std::vector<std::string>{"爸爸妈妈", "你好"}));  // one word in the word list
    const auto closures = [](const pipeline::Schedule& s) {
      return std::count_if(s.visemes.begin(), s.visemes.end(), [](const auto& v) { return v.viseme == 1; });
    };
    QCOMPARE(closures(a), closures(b));
    QVERIFY(closures(a) >= 4);
    QVERIFY2(std::abs(a.duration - b.duration) < 0.05, qPrintable(QString("%1 vs %2 s").arg(a.duration).arg(b.duration)));
    // A character the dictionary does not have is reported, not spoken as noise.
    auto unknown = run(pipeline::textJob("你好\xF0\xAA\x9C\x80", "zh"));  // U+2A700, a rare extension-C ideograph
    QVERIFY(unknown.ok());
    QCOMPARE(unknown->warnings.size(), std::size_t(1));
    QVERIFY2(unknown->warnings[0].find("no reading") != std::string::npos, unknown->warnings[0].c_str());
    // ...by itself and where it is: the third character of the text.
    QVERIFY2(unknown->warnings[0].rfind("<text>:1:3: the Chinese character '\xF0\xAA\x9C\x80'", 0) == 0, unknown->warnings[0].c_str());
    QCOMPARE(scheduleOf(*unknown).words.size(), std::size_t(1));
    // In a script, the line and column of the character in the file.
    auto scripted = run(pipeline::scriptJob("<script version=\"1\" lang=\"zh\">\n  <sentence>你好，\xF0\xAA\x9C\x80。</sentence>\n</script>", "odd.xml"));
    QVERIFY(scripted.ok());
    QCOMPARE(scripted->warnings.size(), std::size_t(1));
    QVERIFY2(scripted->warnings[0].rfind("odd.xml:2:16:", 0) == 0, scripted->warnings[0].c_str());
  }

  // "Hello 你好": the English word with the English voice and phoneme map, the Mandarin with
  // the Mandarin ones; the mouth moves on both, and nothing is left without a viseme.
  void aSentenceMayChangeLanguage() {
    auto mixed = run(pipeline::textJob("Hello 你好, how are you?", "zh"));
    QVERIFY2(mixed.ok(), mixed.ok() ? "" : mixed.error().message.c_str());
    for (const auto& w : mixed->warnings) QFAIL(w.c_str());
    const auto s = scheduleOf(*mixed);
    std::vector<std::string> words;
    for (const auto& w : s.words) words.push_back(w.text);
    QCOMPARE(words, (std::vector<std::string>{"Hello", "你好", "how", "are", "you"}));
    const auto spokenVisemes = [&](double from, double to) {
      return std::count_if(s.visemes.begin(), s.visemes.end(),
                           [&](const auto& v) { return v.viseme != speech::kNeutralViseme && v.start >= from - 1e-6 && v.start < to; });
    };
    QVERIFY(spokenVisemes(s.words[0].start, s.words[0].end) >= 2);  // h-e-l-o
    QVERIFY(spokenVisemes(s.words[1].start, s.words[1].end) >= 2);  // n-i h-ao
    QVERIFY(s.words[1].start >= s.words[0].end - 1e-6);
    // Chinese given as English is read as Mandarin, not spelt as one long English "word".
    auto forgot = run(pipeline::textJob("你好，我们走吧。", "en"));
    auto told = run(pipeline::textJob("你好，我们走吧。", "zh"));
    QVERIFY(forgot.ok() && told.ok());
    QCOMPARE(scheduleOf(*forgot).words.size(), scheduleOf(*told).words.size());
    QVERIFY(std::abs(scheduleOf(*forgot).duration - scheduleOf(*told).duration) < 0.05);
  }

  // espeak-ng speaks "I am", "that the" and "on the" as one unit and fires the second word's
  // mark at the end of it; every word still gets its own stretch of sound, in order.
  void everyWordIsHeardForItsOwnTime() {
    const char* english =
        "I am sure that the library will not close before the evening, so you can return the book on the way home and still have "
        "time to look at the new magazines that arrived this morning from the printer in the city, which is not far from the "
        "station where the trains stop.";
    for (const auto& [text, language] : {std::pair{english, "en"}, std::pair{"我们明天下午三点在图书馆门口见面，好不好？", "zh"}}) {
      auto job = run(pipeline::textJob(text, language));
      QVERIFY(job.ok());
      const auto s = scheduleOf(*job);
      QVERIFY(s.words.size() > 8);
      for (std::size_t i = 0; i < s.words.size(); ++i) {
        const auto& w = s.words[i];
        QVERIFY2(w.end - w.start >= 0.04, qPrintable(QString("%1: %2–%3 s").arg(QString::fromStdString(w.text)).arg(w.start).arg(w.end)));
        if (i) QVERIFY(w.start >= s.words[i - 1].end - 1e-9);
      }
      // A word ends with its sound: the comma's pause lies between "evening" and "so".
      if (std::string(language) == "en") QVERIFY(s.words[12].start - s.words[11].end > 0.05);
    }
  }

  // An expression the face does not know, or a gesture function outside the taxonomy, is named
  // where it is written, with the names meant.
  void unknownNamesAreWarnedAbout() {
    pipeline::StageContext context = context_;
    context.expressions = {"happiness", "joy", "sadness", "interest"};
    context.gestureFunctions = {"greeting", "farewell", "offer"};
    auto p = pipeline::Pipeline::standard(pipeline::StageRegistry::withBuiltins(), context);
    QVERIFY(p.ok());
    auto job = (*p)->submit(pipeline::scriptJob("<script version=\"1\">\n<sentence><expression name=\"happy\">Great</expression> news.</sentence>\n</script>",
                                                "mood.xml")).get();
    QVERIFY(job.ok());
    QCOMPARE(job->warnings.size(), std::size_t(1));
    QVERIFY2(job->warnings[0].rfind("mood.xml:2:", 0) == 0 && job->warnings[0].find("unknown expression 'happy' (did you mean happiness?)") != std::string::npos,
             job->warnings[0].c_str());
    auto known = (*p)->submit(pipeline::scriptJob("<script version=\"1\"><sentence><expression name=\"joy\">Great</expression>.</sentence></script>", "ok.xml")).get();
    QVERIFY(known.ok() && known->warnings.empty());
    auto wave = (*p)->submit(pipeline::scriptJob("<script version=\"1\"><sentence><gesture function=\"greet\">Hello</gesture>.</sentence></script>", "wave.xml")).get();
    QVERIFY(wave.ok());
    QCOMPARE(wave->warnings.size(), std::size_t(1));
    QVERIFY2(wave->warnings[0].find("unknown gesture function 'greet' (did you mean greeting?)") != std::string::npos, wave->warnings[0].c_str());
  }

  void gazeIsScheduledOnItsWord() {
    auto job = run(pipeline::scriptJob("<script version=\"1\"><sentence>Look <gaze target=\"left\"/>over there, by the window.</sentence></script>", "gaze.xml"));
    QVERIFY2(job.ok(), job.ok() ? "" : job.error().message.c_str());
    const auto s = scheduleOf(*job);
    QCOMPARE(s.gaze.size(), std::size_t(1));
    QCOMPARE(s.gaze[0].kind, std::string("left"));
    QCOMPARE(s.gaze[0].start, s.words[1].start);  // from "over" to the end of the sentence
    QVERIFY(s.gaze[0].end >= s.words.back().start);
    const player::SchedulePlayer performer(s, nullptr, nullptr);
    QVERIFY(performer.gazeAt(0.5 * (s.gaze[0].start + s.gaze[0].end)).yaw > 0.3f);
    QCOMPARE(performer.gazeAt(s.gaze[0].start - 0.01).yaw, 0.0f);
  }

  // A script can switch the player's own layers off: the schedule carries the switches, the
  // control protocol keeps them, a bad value is refused with its line.
  void aScriptSwitchesBlinksAndLifeOff() {
    auto job = run(pipeline::scriptJob("<script version=\"1\" blinks=\"off\" life=\"off\"><sentence>Hold still, please.</sentence></script>", "still.xml"));
    QVERIFY2(job.ok(), job.ok() ? "" : job.error().message.c_str());
    auto s = scheduleOf(*job);
    QVERIFY(!s.blinks && !s.life);
    pugi::xml_document protocol;
    pipeline::writeControlProtocol(s, protocol);
    std::ostringstream text;
    protocol.save(text);
    auto xml = XmlFile::parse(text.str(), "still-protocol.xml");
    QVERIFY(xml.ok());
    auto read = pipeline::readControlProtocol(*xml);
    QVERIFY2(read.ok(), read.ok() ? "" : read.error().message.c_str());
    QVERIFY(!read->blinks && !read->life);
    auto defaults = run(pipeline::scriptJob("<script version=\"1\"><sentence>Hello there.</sentence></script>", "lively.xml"));
    QVERIFY(defaults.ok() && defaults->schedule->blinks && defaults->schedule->life);
    auto bad = run(pipeline::scriptJob("<script version=\"1\"\n life=\"sometimes\"><sentence>Hi.</sentence></script>", "bad.xml"));
    QVERIFY(!bad.ok());
    QVERIFY2(bad.error().message.find("bad.xml:1") != std::string::npos && bad.error().message.find("on or off") != std::string::npos,
             bad.error().message.c_str());
  }

  void emptyTextGivesASilentValidSchedule() {
    auto job = run(pipeline::textJob("", "en"));
    QVERIFY2(job.ok(), job.ok() ? "" : job.error().message.c_str());
    const auto s = scheduleOf(*job);
    QVERIFY(s.words.empty() && s.visemes.empty());
    QCOMPARE(s.duration, 0.0);
  }

  void severalAtOnceEqualOneAtATime() {
    const std::vector<std::pair<std::string, std::string>> texts = {
        {"Good morning, how are you?", "en"}, {"ni3 hao3, xie4 xie4", "zh"}, {"Please sign here.", "en"}, {"Bob met Pam.", "en"}};
    std::vector<std::future<Result<pipeline::Job>>> together;
    for (const auto& [text, lang] : texts) together.push_back(pipeline_->submit(pipeline::textJob(text, lang)));
    for (std::size_t i = 0; i < texts.size(); ++i) {
      auto a = together[i].get();
      auto b = run(pipeline::textJob(texts[i].first, texts[i].second));
      QVERIFY(a.ok() && b.ok());
      const auto sa = scheduleOf(*a), sb = scheduleOf(*b);
      QCOMPARE(sa.words.size(), sb.words.size());
      QCOMPARE(sa.visemes.size(), sb.visemes.size());
      for (std::size_t k = 0; k < sa.visemes.size(); ++k) QCOMPARE(sa.visemes[k].viseme, sb.visemes[k].viseme);
      QCOMPARE(sa.gestures.size(), sb.gestures.size());
    }
  }

  void eventBasedAndTimeBasedSchedulesAgree() {
    pipeline::StageContext eventContext = context_;
    eventContext.eventBased = true;
    auto events = pipeline::Pipeline::standard(pipeline::StageRegistry::withBuiltins(), eventContext);
    QVERIFY(events.ok());
    std::ifstream in(test::sourcePath("samples/scripts/welcome.xml"));
    const std::string script(std::istreambuf_iterator<char>(in), {});
    auto a = (*events)->submit(pipeline::scriptJob(script, "welcome.xml")).get();
    auto b = run(pipeline::scriptJob(script, "welcome.xml"));
    QVERIFY(a.ok() && b.ok());
    const auto sa = scheduleOf(*a), sb = scheduleOf(*b);
    QCOMPARE(sa.visemes.size(), sb.visemes.size());
    // Two syntheses differ by espeak-ng's run-to-run variation, which adds up over sentences; so
    // each viseme is compared where it stands within its word.
    auto withinWord = [](const pipeline::Schedule& s, double t) {
      std::size_t k = 0;
      for (std::size_t w = 0; w < s.words.size(); ++w)
        if (s.words[w].start <= t + 1e-9) k = w;
      return std::make_pair(k, s.words.empty() ? t : t - s.words[k].start);
    };
    for (std::size_t i = 0; i < sa.visemes.size(); ++i) {
      QCOMPARE(sa.visemes[i].viseme, sb.visemes[i].viseme);
      const auto [wa, ta] = withinWord(sa, sa.visemes[i].start);
      const auto [wb, tb] = withinWord(sb, sb.visemes[i].start);
      QCOMPARE(wa, wb);
      QVERIFY2(std::abs(ta - tb) <= 1.0 / 30.0, qPrintable(QString("viseme %1: %2 vs %3 into word %4").arg(i).arg(ta).arg(tb).arg(wa)));
    }
    QCOMPARE(sa.gestures.size(), sb.gestures.size());
  }

  void tenThousandWordsStreamInBoundedMemory() {
    // 1,000 sentences of ten words; memory read after the first hundred and at the end.
    const char* words[] = {"the", "avatar", "shows", "people", "where", "forms", "are", "kept", "each", "day"};
    std::string script = "<script version=\"1\" lang=\"en\">\n";
    for (int s = 0; s < 1000; ++s) {
      script += "<sentence>";
      for (const char* w : words) script += std::string(w) + " ";
      script += "</sentence>\n";
    }
    script += "</script>\n";
    auto residentKb = [] {
      QFile status("/proc/self/status");
      status.open(QIODevice::ReadOnly);
      for (const QByteArray& line : status.readAll().split('\n'))
        if (line.startsWith("VmRSS:")) return line.mid(6).trimmed().split(' ').first().toLong();
      return 0L;
    };
    std::size_t spoken = 0, sentences = 0;
    long early = 0;
    double last = -1.0;
    auto summary = pipeline::streamScript(*pipeline_, script, "long.xml", [&](const pipeline::Job&, const pipeline::Schedule& sentence, double at) {
      for (const auto& w : sentence.words) {
        ++spoken;
        if (at + w.start < last - 1e-9) return Status(Error{"words out of order"});
        last = at + w.start;
      }
      if (++sentences == 100) early = residentKb();
      return success();
    });
    QVERIFY2(summary.ok(), summary.ok() ? "" : summary.error().message.c_str());
    const long late = residentKb();
    qInfo("10,000 words: %zu sentences, %.0f s of speech; resident %ld kB after 100 sentences, %ld kB after 1,000",
          summary->sentences, summary->duration, early, late);
    QCOMPARE(spoken, std::size_t(10000));
    QCOMPARE(summary->sentences, std::size_t(1000));
    QVERIFY(summary->duration > 1000.0);
    QVERIFY2(late - early < 20 * 1024, "memory grew with the script's length");
  }

  void configuredPipelineWithAUserStage() {
    QTemporaryDir dir;
    const std::string config = dir.filePath("pipeline.xml").toStdString();
    std::ofstream(config) << "<pipeline version=\"1\">\n <stage name=\"parse\"/>\n <stage name=\"recommend\"/>\n"
                             " <stage name=\"no-gestures\"/>\n <stage name=\"tts\"/>\n <stage name=\"lipsync\"/>\n <stage name=\"compile\"/>\n</pipeline>\n";
    auto registry = pipeline::StageRegistry::withBuiltins();
    registry.add("no-gestures", [](const pipeline::StageContext&, const pugi::xml_node&) -> Result<std::unique_ptr<pipeline::PipelineStage>> {
      return std::unique_ptr<pipeline::PipelineStage>(new NoGestures());
    });
    auto p = pipeline::Pipeline::fromConfig(config, registry, context_);
    QVERIFY2(p.ok(), p.ok() ? "" : p.error().message.c_str());
    QCOMPARE((*p)->stageCount(), std::size_t(6));
    auto job = (*p)->submit(pipeline::textJob("Hello, you are welcome here.", "en")).get();
    QVERIFY(job.ok());
    QVERIFY(scheduleOf(*job).gestures.empty());
    // An unknown stage is an error on its line.
    std::ofstream(config) << "<pipeline version=\"1\">\n <stage name=\"parse\"/>\n <stage name=\"sparkle\"/>\n</pipeline>\n";
    auto bad = pipeline::Pipeline::fromConfig(config, registry, context_);
    QVERIFY(!bad.ok());
    QVERIFY2(bad.error().message.rfind(config + ":3:", 0) == 0, bad.error().message.c_str());
  }
};

QTEST_APPLESS_MAIN(TestPipeline)
#include "test_pipeline.moc"
