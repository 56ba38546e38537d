// Speech with the real espeak-ng: every phoneme our voices emit has a viseme, Mandarin comes
// out as Mandarin, the lips meet on every b, p and m, visemes start on their phonemes, nothing
// shorter than a frame flickers, and the engine answers from its own thread in order.
#include <QtTest>

#include "plugins/opencc/opencc_scripts.h"
#include "runtime/speech/mandarin_reader.h"

#include <set>
#include <thread>

#include "plugins/espeak/espeak_engine.h"
#include "runtime/face/face_metrics.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/speech/event_lip_sync.h"
#include "runtime/speech/viseme_track.h"
#include "test_support.h"

using namespace avatara;

namespace {

// Words that between them use every English phoneme espeak-ng's "en" voice has: every vowel
// and diphthong, r-coloured vowels, syllabic l and n, every consonant.
const char* const kEnglishWords =
    "bat bet bit but boot book bought bait bite boat bout boy beer bear bar bore poor burn about "
    "father palm lot cloth thought goose foot strut nurse comma letter happy kit dress trap face "
    "price choice mouth goat near square start north force cure bottle button little rhythm "
    "pin bin tin din kin gin chin jaw fin vine thin this sin zoo shin measure hat man net sing "
    "lot rat yes wet loch uh-oh water better butter city party garden the a an of to and "
    "hour our fire tire player lawyer ruin poem idea area media piano radio video museum create "
    "usual casual genre vision azure treasure question nature picture judge edge huge cute "
    "one two three four five six seven eight nine ten eleven twelve hundred thousand million";

std::vector<std::string> pinyinSyllables() {
  const char* initials[] = {"", "b", "p", "m", "f", "d", "t", "n", "l", "g", "k", "h", "j", "q",
                            "x", "zh", "ch", "sh", "r", "z", "c", "s", "y", "w"};
  const char* finals[] = {"a", "o", "e", "i", "u", "v", "ai", "ei", "ao", "ou", "an", "en", "ang", "eng", "ong",
                          "er", "ia", "ie", "iao", "iu", "ian", "in", "iang", "ing", "iong", "ua", "uo", "uai",
                          "ui", "uan", "un", "uang", "ue", "ve", "van", "vn"};
  std::vector<std::string> lines;
  for (const char* i : initials)
    for (const char* f : finals) {
      std::string line;
      for (int tone = 1; tone <= 5; ++tone) line += std::string(i) + f + std::to_string(tone) + " ";
      lines.push_back(line);
    }
  return lines;
}

std::vector<std::string> phonemesOf(const speech::Speech& s) {
  std::vector<std::string> out;
  for (const auto& e : s.events)
    if (e.kind == speech::SpeechEventKind::Phoneme) out.push_back(e.name);
  return out;
}

}  // namespace

class TestSpeech : public QObject {
  Q_OBJECT

  std::unique_ptr<plugins::EspeakEngine> engine_;
  model::Avatar avatar_;
  speech::PhonemeMap english_, mandarin_;

  speech::Speech say(const std::string& text, const std::string& language) {
    auto s = engine_->synthesize({text, language, false});
    if (!s) qFatal("%s", s.error().message.c_str());
    return std::move(s).value();
  }

 private slots:
  void initTestCase() {
    auto engine = plugins::EspeakEngine::create();
    QVERIFY2(engine.ok(), engine.ok() ? "" : engine.error().message.c_str());
    engine_ = std::move(engine).value();
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY(avatar.ok());
    avatar_ = std::move(avatar).value();
    auto en = speech::loadPhonemeMap(avatar_.phonemeMap("en"));
    auto zh = speech::loadPhonemeMap(avatar_.phonemeMap("zh"));
    QVERIFY(en.ok() && zh.ok());
    english_ = *en;
    mandarin_ = *zh;
  }

  void everyEnglishPhonemeHasAViseme() {
    std::set<std::string> seen, missing;
    std::istringstream words(kEnglishWords);
    std::string word;
    while (words >> word)
      for (const auto& p : phonemesOf(say(word, "en"))) {
        seen.insert(p);
        if (!english_.visemeOf(p)) missing.insert(p);
      }
    QString list;
    for (const auto& m : missing) list += QString::fromStdString(m) + " ";
    QVERIFY2(missing.empty(), qPrintable("unmapped English phonemes: " + list));
    QVERIFY(seen.size() > 40);
  }

  void everyMandarinPhonemeHasAViseme() {
    std::set<std::string> seen, missing;
    for (const auto& line : pinyinSyllables())
      for (const auto& p : phonemesOf(say(line, "zh"))) {
        seen.insert(p);
        if (!mandarin_.visemeOf(p)) missing.insert(p);
      }
    QString list;
    for (const auto& m : missing) list += QString::fromStdString(m) + " ";
    QVERIFY2(missing.empty(), qPrintable("unmapped Mandarin phonemes: " + list));
    QVERIFY(seen.size() > 40);
  }

  void mandarinIsSpokenAsMandarin() {
    // "ni3 hao3" through cmn-latn-pinyin: n i, then the Mandarin h (X) and the final ao (Au).
    const auto phonemes = phonemesOf(say("ni3 hao3", "zh"));
    QVERIFY(std::find(phonemes.begin(), phonemes.end(), "X") != phonemes.end());
    QVERIFY(std::find(phonemes.begin(), phonemes.end(), "Au") != phonemes.end());
    // Not the English reading of the tone digit ("three": T r i:).
    QVERIFY(std::find(phonemes.begin(), phonemes.end(), "T") == phonemes.end());
    // The English voice reads the same text otherwise: it says the digits.
    const auto english = phonemesOf(say("ni3 hao3", "en"));
    QVERIFY(std::find(english.begin(), english.end(), "T") != english.end());
    // A duration that fits its syllables: "ba4 ba5 ma1 ma5 ni3 hao3" is six syllables.
    const auto six = say("ba4 ba5 ma1 ma5 ni3 hao3", "zh");
    QVERIFY2(six.duration() > 6 * 0.12 && six.duration() < 6 * 0.45, qPrintable(QString::number(six.duration())));
  }

  void lipsMeetOnEveryBilabial_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("language");
    QTest::addColumn<int>("bilabials");
    QTest::newRow("Bob met Pam by the pub") << "Bob met Pam by the pub." << "en" << 8;
    QTest::newRow("ba ba ma ma") << "ba4 ba5 ma1 ma5" << "zh" << 4;
    QTest::newRow("爸爸妈妈") << "爸爸妈妈" << "zh" << 4;
  }

  void lipsMeetOnEveryBilabial() {
    QFETCH(QString, text);
    QFETCH(QString, language);
    QFETCH(int, bilabials);
    std::string read = text.toStdString();
    if (speech::MandarinReader::hasHan(read)) {
      // Chinese characters are read as pinyin with the avatar's reading dictionaries, as the
      // pipeline's parse stage does.
      auto reader = speech::MandarinReader::load(avatar_.readings().at("zh"), *plugins::OpenccScripts::create());
      QVERIFY2(reader.ok(), reader.ok() ? "" : reader.error().message.c_str());
      read = reader->read(read).pinyin();
      QCOMPARE(QString::fromStdString(read).left(7), QString("ba4 ba5"));
    }
    const auto spoken = say(read, language.toStdString());
    const auto& map = language == "en" ? english_ : mandarin_;
    const auto track = speech::lipSync(spoken, map);
    QVERIFY(track.unmapped.empty());
    auto face = face::loadFaceModel(avatar_);
    QVERIFY(face.ok());
    const model::AvatarFrame rest = model::restFrame(avatar_);
    auto gapAt = [&](double t) {
      face::FaceBlend blend(face->rig, face->bound);
      for (const auto& [v, w] : track.weightsAt(t)) blend.addViseme(*face->bound.viseme(v), w);
      model::AvatarFrame frame = rest;
      face::evaluate(avatar_, face->rig, blend.pose(), frame);
      const auto m = face::measure(avatar_, *face, rest, frame);
      return *m.lipGap - *m.restLipGap;
    };
    // Each b, p and m of the speech lies in a viseme-1 segment, and there the lips are closed.
    int found = 0;
    float widest = 0.0f;
    for (const auto& e : spoken.events) {
      if (e.kind != speech::SpeechEventKind::Phoneme || (e.name != "b" && e.name != "p" && e.name != "m" && e.name != "ph")) continue;
      ++found;
      const double t = spoken.seconds(e.sample) + 0.01;
      const auto* segment = track.segmentAt(t);
      QVERIFY2(segment && segment->viseme == 1, qPrintable(QString("%1 at %2 s").arg(QString::fromStdString(e.name)).arg(t)));
      const double centre = 0.5 * (segment->start + segment->end);
      widest = std::max(widest, gapAt(centre));
    }
    QCOMPARE(found, bilabials);
    // Open vowels open the mouth by several millimetres; at every bilabial it stays shut.
    float open = 0.0f;
    for (const auto& s : track.segments)
      if (s.viseme >= 9 && s.viseme <= 15) open = std::max(open, gapAt(0.5 * (s.start + s.end)));
    qInfo("widest lip gap at a bilabial %.2f mm; at open vowels up to %.2f mm", widest * 1e3, open * 1e3);
    QVERIFY(open > 0.004f);
    QVERIFY(widest < 0.0012f);
  }

  void visemesStartOnTheirPhonemesAndNeverFlicker() {
    const double fps = 30.0;
    const auto spoken = say("The quick brown fox jumps over the lazy dog, then sleeps.", "en");
    speech::LipSyncOptions options;
    options.framesPerSecond = fps;
    const auto track = speech::lipSync(spoken, english_, options);
    std::vector<double> phonemeTimes;
    for (const auto& e : spoken.events)
      if (e.kind == speech::SpeechEventKind::Phoneme) phonemeTimes.push_back(spoken.seconds(e.sample));
    QVERIFY(track.segments.size() > 10);
    for (const auto& s : track.segments) {
      // Starts within a frame of some phoneme's onset (a stretched closure moves by less).
      double nearest = 1e9;
      for (double t : phonemeTimes) nearest = std::min(nearest, std::abs(t - s.start));
      QVERIFY2(nearest <= 1.0 / fps + 1e-9, qPrintable(QString("segment at %1 s is %2 s from a phoneme").arg(s.start).arg(nearest)));
      // Lasts at least a frame: too short a viseme was absorbed or stretched, never shown alone.
      QVERIFY2(s.end - s.start >= 1.0 / fps - 1e-6, qPrintable(QString("%1 s long").arg(s.end - s.start)));
    }
  }

  void eventBasedAgreesWithTimeBased_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("language");
    QTest::newRow("en") << "The quick brown fox jumps over the lazy dog, and Bob met Pam by the pub." << "en";
    QTest::newRow("zh") << "ni3 hao3, wo3 men5 qu4 chi1 fan4 ba5. ba4 ba5 ma1 ma5 dou1 lai2 le5." << "zh";
  }

  void eventBasedAgreesWithTimeBased() {
    QFETCH(QString, text);
    QFETCH(QString, language);
    const auto& map = language == "en" ? english_ : mandarin_;
    const double fps = 30.0;
    speech::LipSyncOptions options;
    options.framesPerSecond = fps;
    // Event-based: visemes handed on while espeak-ng is still producing the speech.
    std::vector<speech::VisemeSegment> live;
    std::size_t eventsSeen = 0, emittedWhileSpeaking = 0;
    const int rate = engine_->sampleRate();
    speech::EventLipSync events(map, options, [&](const speech::VisemeSegment& s) { live.push_back(s); });
    auto spoken = engine_->synthesize({text.toStdString(), language.toStdString(), false}, [&](const speech::SpeechEvent& e) {
      ++eventsSeen;
      events.onEvent(e, rate);
    });
    QVERIFY(spoken.ok());
    emittedWhileSpeaking = live.size();
    events.finish(spoken->duration());
    // Time-based: from the finished timings.
    const auto track = speech::lipSync(*spoken, map, options);
    QVERIFY(eventsSeen > 20);
    QVERIFY2(emittedWhileSpeaking > track.segments.size() / 2, "most visemes are decided before the speech ends");
    QCOMPARE(live.size(), track.segments.size());
    for (std::size_t i = 0; i < live.size(); ++i) {
      QCOMPARE(live[i].viseme, track.segments[i].viseme);
      QVERIFY(std::abs(live[i].start - track.segments[i].start) <= 1.0 / fps);
      QVERIFY(std::abs(live[i].end - track.segments[i].end) <= 1.0 / fps);
    }
  }

  void emptyTextIsSilentAndValid() {
    const auto spoken = say("", "en");
    const auto track = speech::lipSync(spoken, english_);
    QVERIFY(track.segments.empty() || track.segments.front().viseme == speech::kNeutralViseme);
    const auto weights = track.weightsAt(0.5);
    QCOMPARE(weights.size(), std::size_t(1));
    QCOMPARE(weights[0].first, speech::kNeutralViseme);
  }

  void theWorkerAnswersInOrderFromItsOwnThread() {
    auto engine = plugins::EspeakEngine::create();
    QVERIFY(engine.ok());
    speech::TtsWorker worker(std::move(engine).value());
    const std::vector<std::pair<std::string, std::string>> requests = {
        {"Hello there.", "en"}, {"ni3 hao3", "zh"}, {"Good morning, everyone.", "en"}, {"xie4 xie4", "zh"}};
    // From two threads at once; each answer must be the same speech as the request synthesised
    // alone: the same phonemes, and the same length to within espeak-ng's own run-to-run
    // variation (its pauses at a message's edges differ by up to some tens of milliseconds).
    std::vector<std::future<Result<speech::Speech>>> answers(requests.size());
    std::thread a([&] { for (std::size_t i = 0; i < requests.size(); i += 2) answers[i] = worker.submit({requests[i].first, requests[i].second, false}); });
    std::thread b([&] { for (std::size_t i = 1; i < requests.size(); i += 2) answers[i] = worker.submit({requests[i].first, requests[i].second, false}); });
    a.join();
    b.join();
    for (std::size_t i = 0; i < requests.size(); ++i) {
      auto got = answers[i].get();
      QVERIFY(got.ok());
      const auto alone = say(requests[i].first, requests[i].second);
      QCOMPARE(phonemesOf(*got), phonemesOf(alone));
      QVERIFY2(std::abs(got->duration() - alone.duration()) < 0.1 * alone.duration(),
               qPrintable(QString("%1: %2 s in the worker, %3 s alone").arg(QString::fromStdString(requests[i].first)).arg(got->duration()).arg(alone.duration())));
    }
  }
};

QTEST_APPLESS_MAIN(TestSpeech)
#include "test_speech.moc"
