// Recorded speech, lip-synced from its transcript: the pocketsphinx aligner against what
// espeak-ng said it spoke (sentences written for this test, never tuned on), and on real human
// recordings Debian ships (alsa-utils' channel announcements): the lips close for b, p and m
// when the speaker's do, visemes begin where the sounds begin, words sit on the voice and the
// pauses stay closed; `avatara lipsync` and `say --audio` from the command line, and bad input.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "cli_support.h"
#include "plugins/espeak/espeak_engine.h"
#include "plugins/ffmpeg/ffmpeg_audio.h"
#include "plugins/pocketsphinx/recording_reader.h"
#include "plugins/pocketsphinx/transcript_aligner.h"
#include "runtime/core/xml_file.h"
#include "runtime/pipeline/recorded_speech.h"
#include "runtime/speech/frame_classifier.h"
#include "runtime/speech/mandarin_reader.h"
#include "runtime/speech/phoneme_map.h"
#include "runtime/speech/script_decoder.h"
#include "runtime/speech/frame_features.h"
#include "test_support.h"
#include "viseme_corpora.h"

using namespace avatara;

namespace {

// Issue 14's floors: lips closed within ±60 ms of b/p/m onsets, on held-out synthetic speech (both
// languages) and on a real voice without its transcript.
constexpr double kSyntheticClosureFloor = 0.95;
// Reached: 0.903 with the English model's prior for closed lips (0.744 without; issue 14 asks
// 0.90); the floor keeps it from sliding back.
constexpr double kRealClosureFloor = 0.85;
// The price of that prior: closed lips shown while speaking with no b, p or m within 60 ms of
// them, 46 % of those shown on the real voice (18 % without it). It must not grow into chatter.
constexpr double kMostClosuresElsewhere = 0.55;
// flite's voices on unseen sentences, no target in the issue: reached 0.93 over awb and slt
// (0.34 before they were in training, 0.66 before the prior), less a margin.
constexpr double kOtherVoicesClosureFloor = 0.85;
// gcin-voice's syllables alone, no target in the issue: what the model reaches, less a margin.
constexpr double kRealMandarinClosureFloor = 0.25;

}  // namespace

class TestRecordedSpeech : public QObject {
  Q_OBJECT

  std::unique_ptr<plugins::EspeakEngine> espeak_;
  plugins::TranscriptAligner* aligner_ = nullptr;  // the process's, with espeak-ng for words it lacks
  speech::PhonemeMap espeakMap_, arpabetMap_;
  QTemporaryDir dir_;

  // espeak-ng speaks each sentence (`language`, its own voice), the classifier hears it; against
  // the voice's own phoneme times through `map`.
  corpora::Evaluation classifyHeldOut(const speech::FrameClassifier& classifier, const std::vector<std::string>& sentences,
                                      const std::string& language, const speech::PhonemeMap& map) {
    corpora::Evaluation e;
    std::mt19937 random(7);
    for (const std::string& sentence : sentences) {
      auto r = corpora::synthesise(*espeak_, sentence, language, {}, map, random);
      if (!r) qFatal("%s", r.error().message.c_str());
      corpora::evaluate(*r, classifier.classify(r->samples), e);
    }
    return e;
  }

  // The real voice prompts held out of training, each aligned with its transcript: the reference
  // for real speech (made once, used by several tests).
  std::vector<corpora::LabelledRecording> heldOutPrompts_;
  const std::vector<corpora::LabelledRecording>& heldOutPrompts() {
    if (!heldOutPrompts_.empty()) return heldOutPrompts_;
    auto prompts = corpora::recordedPrompts();
    if (!prompts) qFatal("%s", prompts.error().message.c_str());
    for (const auto& p : *prompts)
      if (corpora::heldOut(p.name))
        if (auto r = corpora::alignedPrompt(p, *aligner_, arpabetMap_)) heldOutPrompts_.push_back(std::move(r).value());
    return heldOutPrompts_;
  }

  static std::vector<std::string> sentencesOf(const std::string& file) {
    std::ifstream in(file);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#') out.push_back(line.substr(0, line.find('\t')));
    return out;
  }

 private slots:
  void initTestCase() {
    auto engine = plugins::EspeakEngine::create();
    QVERIFY(engine.ok());
    espeak_ = std::move(engine).value();
    auto aligner = plugins::sharedAligner();
    QVERIFY2(aligner.ok(), aligner.ok() ? "" : aligner.error().message.c_str());
    aligner_ = *aligner;
    auto a = speech::loadPhonemeMap(test::sourcePath("samples/speech/phonemes_en.xml"));
    auto b = speech::loadPhonemeMap(test::sourcePath("samples/speech/phonemes_en_arpabet.xml"));
    QVERIFY(a.ok() && b.ok());
    espeakMap_ = *a, arpabetMap_ = *b;
  }

  // espeak-ng speaks each sentence and says when each phoneme begins; the aligner, given the
  // sound (through ffmpeg, resampled to 16 kHz) and the words, must find the same.
  void syntheticSpeechAlignsWithWhatWasSpoken() {
    const std::vector<std::string> sentences = {
        "Maybe the postman brought a parcel from my brother.",
        "Please bring the map back by Monday morning.",
        "Bob paid a nominal amount for the pumpkin pie.",
        "The museum opens at nine and closes at five.",
        "A big blue balloon floated above the bridge.",
        "Send me a photograph of the empty room.",
        "My mother bakes bread every Sunday.",
        "We will meet by the bus stop at the market.",
    };
    // The reference: espeak's phonemes as visemes, each until the next (a voiceless stop from
    // its closure); the aligner's phones as the lip-sync makes a schedule of them.
    corpora::Evaluation c;
    std::mt19937 random(3);
    for (const std::string& sentence : sentences) {
      auto said = corpora::synthesise(*espeak_, sentence, "en", {}, espeakMap_, random);
      QVERIFY2(said.ok(), said.ok() ? "" : said.error().message.c_str());
      auto alignment = aligner_->align(said->samples, sentence);
      QVERIFY2(alignment.ok(), alignment.ok() ? "" : alignment.error().message.c_str());
      std::vector<pipeline::RecognisedPhone> phones;
      for (const auto& p : alignment->phones) phones.push_back({p.phone, p.start, p.end});
      const pipeline::Schedule s = pipeline::recordedSpeechSchedule({}, phones, double(said->samples.size()) / 16000.0, arpabetMap_);
      std::vector<speech::ClassifiedSegment> found;
      for (const auto& v : s.visemes) found.push_back({v.viseme, v.start, v.end});
      corpora::evaluate(*said, found, c);
    }
    qInfo("%s", c.report(std::to_string(sentences.size()) + " sentences, with their transcripts").c_str());
    for (const auto& m : c.misses) qInfo("  missed: %s", m.c_str());
    QVERIFY2(c.closureRate() >= kSyntheticClosureFloor, qPrintable(QString("bilabials hit %1").arg(c.closureRate())));
    QVERIFY(c.onsetPercentile(0.5) <= 0.04);
    QVERIFY(c.onsetPercentile(0.9) <= 0.08);
  }

  // Without a transcript, each 10 ms frame classified into its viseme (the paper's method),
  // on sentences the classifier never heard (tests/data/behaviour/*-unseen.tsv; it was trained
  // on en.tsv and zh.tsv), espeak-ng's phoneme times the reference; noise alone keeps the mouth
  // closed.
  void framesAreClassifiedWithoutATranscript() {
    auto classifier = speech::FrameClassifier::load(test::sourcePath("samples/speech/visemes_en.model"));
    QVERIFY2(classifier.ok(), classifier.ok() ? "" : classifier.error().message.c_str());
    const std::vector<std::string> sentences = sentencesOf(test::sourcePath("tests/data/behaviour/en-unseen.tsv"));
    QVERIFY(sentences.size() >= 20);
    const corpora::Evaluation c = classifyHeldOut(*classifier, sentences, "en", espeakMap_);
    qInfo("%s", c.report(std::to_string(sentences.size()) + " unseen sentences, no transcript").c_str());
    for (const auto& m : c.misses) qInfo("  missed: %s", m.c_str());
    QVERIFY2(c.closureRate() >= kSyntheticClosureFloor, qPrintable(QString::number(c.closureRate())));
    QVERIFY2(c.frameAgreement() >= 0.80, qPrintable(QString::number(c.frameAgreement())));
    QVERIFY(c.onsetPercentile(0.5) <= 0.04);
    QVERIFY(c.onsetPercentile(0.9) <= 0.08);
    // Noise alone (alsa-utils' test noise): the mouth stays closed.
    auto noise = plugins::decodeAudio("/usr/share/sounds/alsa/Noise.wav", 16000);
    QVERIFY(noise.ok());
    double neutral = 0, total = 0;
    for (const auto& s : classifier->classify(noise->samples)) {
      total += s.end - s.start;
      if (s.viseme == speech::kNeutralViseme) neutral += s.end - s.start;
    }
    QVERIFY2(neutral >= 0.95 * total, qPrintable(QString("noise is %1 closed").arg(neutral / total)));
    // A damaged model is refused with its name; so is one of the earlier format.
    const QString broken = dir_.filePath("broken.model");
    QFile file(broken);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("avatara-viseme-classifier 2 476 96 20 8\n0.1 0.2 nonsense\n");
    file.close();
    auto refused = speech::FrameClassifier::load(broken.toStdString());
    QVERIFY(!refused.ok());
    QVERIFY(refused.error().message.find("broken.model") != std::string::npos);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write("avatara-viseme-classifier 1 308 96 20 5\n0.1 0.2\n");
    file.close();
    refused = speech::FrameClassifier::load(broken.toStdString());
    QVERIFY(!refused.ok() && refused.error().message.find("make train") != std::string::npos);
    // The decoder's prior for closed lips travels with a model; anything else after the
    // weights is refused, by the file's name and what was expected.
    auto small = speech::FrameClassifier::untrained({4}, 1);
    small.setClosureBias(2.0f);
    const std::string kept = dir_.filePath("biased.model").toStdString();
    QVERIFY(small.save(kept).ok());
    auto loaded = speech::FrameClassifier::load(kept);
    QVERIFY(loaded.ok());
    QCOMPARE(loaded->closureBias(), 2.0f);
    small.setClosureBias(0.0f);
    QVERIFY(small.save(kept).ok());
    std::ofstream(kept, std::ios::app) << "closure-bias\n";
    refused = speech::FrameClassifier::load(kept);
    QVERIFY(!refused.ok());
    QVERIFY2(refused.error().message.find("biased.model") != std::string::npos &&
                 refused.error().message.find("closure-bias X") != std::string::npos,
             refused.error().message.c_str());
  }

  // Music is no speech: the held-out track of asterisk's music on hold (the classifiers were
  // trained on the other four) leaves the mouth at rest, in either language's model.
  void musicLeavesTheMouthAtRest() {
    auto pieces = corpora::music(true);
    QVERIFY2(pieces.ok(), pieces.ok() ? "" : pieces.error().message.c_str());
    for (const char* model : {"samples/speech/visemes_en.model", "samples/speech/visemes_zh.model"}) {
      auto classifier = speech::FrameClassifier::load(test::sourcePath(model));
      QVERIFY(classifier.ok());
      double rest = 0, total = 0;
      for (const auto& p : *pieces)
        for (const auto& s : classifier->classify(p.samples)) {
          total += s.end - s.start;
          if (s.viseme == speech::kNeutralViseme) rest += s.end - s.start;
        }
      qInfo("%s: the mouth at rest %.1f %% of %.0f s of music", model, 100.0 * rest / total, total);
      QVERIFY2(total > 60 && rest >= 0.9 * total, qPrintable(QString("%1 at rest").arg(rest / total)));
    }
  }

  // A real voice without its transcript: Allison's prompts that training never heard, the
  // aligner's phones (from the transcript) the reference.
  void realSpeechIsClassifiedWithoutATranscript() {
    auto classifier = speech::FrameClassifier::load(test::sourcePath("samples/speech/visemes_en.model"));
    QVERIFY(classifier.ok());
    const auto& prompts = heldOutPrompts();
    QVERIFY2(prompts.size() >= 100, qPrintable(QString::number(prompts.size())));
    corpora::Evaluation c;
    for (const auto& r : prompts) corpora::evaluate(r, classifier->classify(r.samples), c);
    qInfo("%s", c.report(std::to_string(prompts.size()) + " held-out voice prompts, no transcript").c_str());
    QVERIFY2(c.closures >= 150, qPrintable(QString::number(c.closures)));
    QVERIFY2(c.closureRate() >= kRealClosureFloor, qPrintable(QString::number(c.closureRate())));
    QVERIFY2(c.elsewhereRate() <= kMostClosuresElsewhere, qPrintable(QString::number(c.elsewhereRate())));
    QVERIFY2(c.frameAgreement() >= 0.60, qPrintable(QString::number(c.frameAgreement())));
  }

  // Other speakers than espeak-ng's formant voice and Allison: unseen sentences said by two of
  // flite's voices (CMU's awb, a Scottish man, and slt, an American woman, made from recordings
  // of them), flite's own segment times the reference. Before flite's voices were in training
  // the model closed the lips at 20 of their 58 b/p/m onsets (slt's: 5 of 29).
  void otherVoicesAreClassifiedWithoutATranscript() {
    auto classifier = speech::FrameClassifier::load(test::sourcePath("samples/speech/visemes_en.model"));
    QVERIFY(classifier.ok());
    const std::vector<std::string> sentences = sentencesOf(test::sourcePath("tests/data/behaviour/en-unseen.tsv"));
    std::mt19937 random(7);
    corpora::Evaluation c;
    for (const char* voice : {"awb", "slt"})
      for (const std::string& sentence : sentences) {
        auto r = corpora::fliteSays(sentence, {voice}, {}, arpabetMap_, random);
        QVERIFY2(r.ok(), r.ok() ? "" : r.error().message.c_str());
        corpora::evaluate(*r, classifier->classify(r->samples), c);
      }
    qInfo("%s", c.report(std::to_string(sentences.size()) + " unseen sentences, flite's awb and slt, no transcript").c_str());
    QVERIFY2(c.closures >= 50, qPrintable(QString::number(c.closures)));
    QVERIFY2(c.closureRate() >= kOtherVoicesClosureFloor, qPrintable(QString::number(c.closureRate())));
    QVERIFY2(c.frameAgreement() >= 0.70, qPrintable(QString::number(c.frameAgreement())));
  }

  // A real voice with its transcript: the schedule the lip-sync makes of the aligner's phones
  // (merging, absorbing what is shorter than a frame) still closes the lips for every b, p and m
  // the aligner found.
  void realSpeechWithItsTranscriptKeepsItsClosures() {
    const auto& prompts = heldOutPrompts();
    QVERIFY(!prompts.empty());
    corpora::Evaluation c;
    for (const auto& r : prompts) {
      std::vector<pipeline::RecognisedPhone> phones;
      // The reference's onsets are the aligner's phones; back to phones through the map's names.
      auto alignment = aligner_->align(r.samples, r.transcript);
      QVERIFY2(alignment.ok(), r.name.c_str());
      for (const auto& p : alignment->phones) phones.push_back({p.phone, p.start, p.end});
      const pipeline::Schedule s = pipeline::recordedSpeechSchedule({}, phones, double(r.samples.size()) / 16000.0, arpabetMap_);
      std::vector<speech::ClassifiedSegment> found;
      for (const auto& v : s.visemes) found.push_back({v.viseme, v.start, v.end});
      corpora::evaluate(r, found, c);
    }
    qInfo("%s", c.report(std::to_string(prompts.size()) + " held-out voice prompts, with their transcripts").c_str());
    for (const auto& m : c.misses) qInfo("  missed: %s", m.c_str());
    QVERIFY2(c.closureRate() >= 0.95, qPrintable(QString::number(c.closureRate())));
  }

  // A real voice live with its script: the held-out prompts fed in 20 ms chunks, the frame
  // classifier's probabilities decoded against the visemes of their transcripts
  // (speech::ScriptDecoder). It trails the sound by at most 200 ms, and against the whole
  // recording's forced alignment it closes the lips at the b, p and m as the aligner does.
  void aRealVoiceIsLipSyncedLiveWithItsScript() {
    auto classifier = speech::FrameClassifier::load(test::sourcePath("samples/speech/visemes_en.model"));
    QVERIFY(classifier.ok());
    const auto& prompts = heldOutPrompts();
    QVERIFY(prompts.size() >= 100);
    corpora::Evaluation c;
    double worst = 0;
    constexpr std::size_t kChunk = 320;  // 20 ms
    for (const auto& r : prompts) {
      auto script = plugins::visemeScript(r.transcript, arpabetMap_);
      QVERIFY2(script.ok(), r.name.c_str());
      speech::LiveVisemes live(*classifier, std::move(script).value());
      for (std::size_t at = 0; at < r.samples.size(); at += kChunk) {
        live.push(std::span<const std::int16_t>(r.samples).subspan(at, std::min(kChunk, r.samples.size() - at)));
        worst = std::max(worst, live.heardSeconds() - live.decidedSeconds());
      }
      live.finish();
      corpora::evaluate(r, live.segments(), c);
    }
    qInfo("live with the script, 20 ms chunks: at most %.0f ms behind the sound; %s", 1e3 * worst,
          c.report(std::to_string(prompts.size()) + " held-out prompts").c_str());
    for (const auto& m : c.misses) qInfo("  missed: %s", m.c_str());
    QVERIFY2(worst <= 0.2, qPrintable(QString::number(worst)));
    QVERIFY2(c.closureRate() >= 0.95, qPrintable(QString::number(c.closureRate())));
    QVERIFY(c.onsetPercentile(0.5) <= 0.04);
    QVERIFY(c.onsetPercentile(0.9) <= 0.08);
  }

  // Live: a recording fed in 20 ms chunks, as a microphone gives it. The decided visemes trail
  // the sound by at most 200 ms, and they are the whole recording's nearly everywhere.
  void liveChunksKeepUpWithTheVoice() {
    auto classifier = speech::FrameClassifier::load(test::sourcePath("samples/speech/visemes_en.model"));
    QVERIFY(classifier.ok());
    const auto& prompts = heldOutPrompts();
    QVERIFY(prompts.size() >= 20);
    corpora::Evaluation whole, live;
    double worst = 0, agree = 0, frames = 0;
    for (std::size_t i = 0; i < 20; ++i) {
      const auto& r = prompts[i];
      const auto all = classifier->classify(r.samples);
      speech::LiveVisemes stream(*classifier);
      const std::span<const std::int16_t> samples(r.samples);
      for (std::size_t at = 0; at < samples.size(); at += 320) {
        stream.push(samples.subspan(at, std::min<std::size_t>(320, samples.size() - at)));
        worst = std::max(worst, stream.heardSeconds() - stream.decidedSeconds());
      }
      stream.finish();
      QCOMPARE(stream.decidedSeconds(), all.empty() ? 0.0 : all.back().end);
      corpora::evaluate(r, all, whole);
      corpora::evaluate(r, stream.segments(), live);
      auto at = [](const std::vector<speech::ClassifiedSegment>& in, double t) {
        for (const auto& s : in)
          if (s.start <= t && t < s.end) return s.viseme;
        return 0;
      };
      for (double t = 0.005; t < stream.decidedSeconds(); t += 0.01, ++frames) agree += at(all, t) == at(stream.segments(), t);
    }
    qInfo("live in 20 ms chunks: at most %.0f ms behind the sound; %.1f %% of frames as the whole recording's; closures %.1f %% "
          "(whole: %.1f %%)", 1e3 * worst, 100.0 * agree / frames, 100.0 * live.closureRate(), 100.0 * whole.closureRate());
    QVERIFY2(worst <= 0.2, qPrintable(QString::number(worst)));
    QVERIFY2(agree >= 0.9 * frames, qPrintable(QString::number(agree / frames)));
    QVERIFY(live.closureRate() >= whole.closureRate() - 0.1);
  }

  // Mandarin, the same way: the unseen sentences read as pinyin (Rime's dictionaries), spoken
  // by the Mandarin voice, classified by the Mandarin model.
  void mandarinFramesAreClassified() {
    auto classifier = speech::FrameClassifier::load(test::sourcePath("samples/speech/visemes_zh.model"));
    QVERIFY2(classifier.ok(), classifier.ok() ? "" : classifier.error().message.c_str());
    auto zhMap = speech::loadPhonemeMap(test::sourcePath("samples/speech/phonemes_zh.xml"));
    QVERIFY(zhMap.ok());
    auto reader = speech::MandarinReader::load({test::dataFile("terra_pinyin.dict.yaml"), test::dataFile("pinyin_simp.dict.yaml")}, nullptr);
    QVERIFY2(reader.ok(), reader.ok() ? "" : reader.error().message.c_str());
    std::vector<std::string> sentences;
    for (const std::string& s : sentencesOf(test::sourcePath("tests/data/behaviour/zh-unseen.tsv"))) sentences.push_back(reader->pinyin(s));
    QVERIFY(sentences.size() >= 20);
    const corpora::Evaluation c = classifyHeldOut(*classifier, sentences, "zh", *zhMap);
    qInfo("%s", c.report(std::to_string(sentences.size()) + " unseen Mandarin sentences").c_str());
    QVERIFY2(c.closureRate() >= kSyntheticClosureFloor, qPrintable(QString::number(c.closureRate())));
    QVERIFY2(c.frameAgreement() >= 0.80, qPrintable(QString::number(c.frameAgreement())));
  }

  // A real Mandarin voice: gcin-voice's recorded syllables, each alone. Those that begin with
  // b, p or m close the lips at the voice's onset more often than those that do not (a model
  // trained on synthetic Mandarin alone: 32 % against 14 %).
  void realMandarinSyllablesCloseForBilabials() {
    auto classifier = speech::FrameClassifier::load(test::sourcePath("samples/speech/visemes_zh.model"));
    QVERIFY(classifier.ok());
    auto syllables = corpora::recordedSyllables();
    QVERIFY2(syllables.ok(), syllables.ok() ? "" : syllables.error().message.c_str());
    corpora::SyllableEvaluation e;
    for (const auto& s : *syllables) corpora::evaluate(s, classifier->classify(s.samples), e);
    qInfo("%zu recorded Mandarin syllables: %s", syllables->size(), e.report().c_str());
    QVERIFY(e.bilabial >= 30 && e.others >= 200);
    const double closed = double(e.closed) / double(e.bilabial), falsely = double(e.falseClosures) / double(e.others);
    QVERIFY2(closed >= kRealMandarinClosureFloor && closed >= 1.5 * falsely, qPrintable(QString("%1 against %2").arg(closed).arg(falsely)));
  }

  // Real voices: the words sit where the voice is loud, the pause between them is quiet and
  // the mouth closed there.
  void realRecordingsKeepWordsOnTheVoice() {
    for (const char* name : {"Front_Center", "Front_Left", "Front_Right", "Rear_Center", "Rear_Left", "Rear_Right", "Side_Left", "Side_Right"}) {
      const std::string file = std::string("/usr/share/sounds/alsa/") + name + ".wav";
      auto heard = plugins::decodeAudio(file, 16000);
      QVERIFY2(heard.ok(), heard.ok() ? "" : heard.error().message.c_str());
      std::string transcript = name;
      std::replace(transcript.begin(), transcript.end(), '_', ' ');
      auto alignment = aligner_->align(heard->samples, transcript);
      QVERIFY2(alignment.ok(), (std::string(name) + ": " + (alignment.ok() ? "" : alignment.error().message)).c_str());
      QCOMPARE(alignment->words.size(), std::size_t(2));
      // Loudness in 10 ms frames, against the recording's own quiet.
      auto rms = [&](double from, double to) {
        const std::size_t a = std::size_t(from * 16000), b = std::min(heard->samples.size(), std::size_t(to * 16000));
        double sum = 0;
        for (std::size_t i = a; i < b; ++i) sum += double(heard->samples[i]) * heard->samples[i];
        return b > a ? std::sqrt(sum / double(b - a)) : 0.0;
      };
      const auto& w = alignment->words;
      QVERIFY2(w[0].end <= w[1].start + 1e-9, name);
      const double inFirst = rms(w[0].start, w[0].end), inSecond = rms(w[1].start, w[1].end);
      const double gap = w[1].start - w[0].end > 0.05 ? rms(w[0].end + 0.01, w[1].start - 0.01) : 0.0;
      QVERIFY2(inFirst > 4 * gap && inSecond > 4 * gap,
               qPrintable(QString("%1: loudness %2, %3 in the words, %4 between").arg(name).arg(inFirst).arg(inSecond).arg(gap)));
      // As a schedule, the pause is the closed mouth.
      std::vector<pipeline::RecognisedWord> words;
      std::vector<pipeline::RecognisedPhone> phones;
      for (const auto& x : alignment->words) words.push_back({x.text, x.start, x.end});
      for (const auto& p : alignment->phones) phones.push_back({p.phone, p.start, p.end});
      const pipeline::Schedule s = pipeline::recordedSpeechSchedule(words, phones, heard->duration(), arpabetMap_);
      if (w[1].start - w[0].end > 0.1) {
        const double middle = 0.5 * (w[0].end + w[1].start);
        bool closed = false;
        for (const auto& v : s.visemes)
          if (v.start <= middle && middle < v.end) closed = v.viseme == speech::kNeutralViseme;
        QVERIFY2(closed, name);
      }
    }
  }

  // BML's prerecorded speech: the recording is heard where the block puts the speech, its
  // words and visemes from it, and the behaviours tied to its sync points follow it.
  void bmlPlaysItsPrerecordedSpeech() {
    QVERIFY(QFile::copy("/usr/share/sounds/alsa/Front_Left.wav", dir_.filePath("announcement.wav")));
    const QString bml = dir_.filePath("prerecorded.bml");
    QFile file(bml);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("<bml xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" id=\"bml1\">\n"
               "  <speech id=\"s1\" start=\"1.0\"><text>Front <sync id=\"t1\"/>left</text>\n"
               "    <description priority=\"1\" type=\"audio/x-wav\"><audiofile ref=\"announcement.wav\"/></description>\n"
               "  </speech>\n"
               "  <head id=\"h1\" lexeme=\"NOD\" start=\"s1:t1\"/>\n"
               "</bml>\n");
    file.close();
    const QString out = dir_.filePath("prerecorded.xml"), wav = dir_.filePath("prerecorded.wav");
    auto run = test::runAvatara({"say", "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--script", bml, "--schedule", out,
                                 "--wav", wav, "--strict"});
    QVERIFY2(run.code == 0, run.err.constData());  // nothing left unrealised
    auto protocol = XmlFile::load(out.toStdString());
    QVERIFY(protocol.ok());
    std::vector<std::pair<std::string, double>> words;
    double nod = -1;
    for (pugi::xml_node n : protocol->root().children()) {
      if (std::string_view(n.name()) == "word") words.push_back({n.attribute("text").value(), n.attribute("start").as_double()});
      if (std::string_view(n.name()) == "head") nod = n.attribute("start").as_double();
    }
    QCOMPARE(words.size(), std::size_t(2));
    QVERIFY(std::abs(words[0].second - 1.0) < 1e-3);  // the speech starts where the block says
    QVERIFY(words[1].second > 1.4 && words[1].second < 2.2);
    QVERIFY(std::abs(nod - words[1].second) < 1e-3);  // the nod on "left", as heard
    // The sound: silence, then the recording.
    auto heard = plugins::decodeAudio(wav.toStdString(), 16000);
    QVERIFY(heard.ok());
    auto loudest = [&](double from, double to) {
      int peak = 0;
      for (std::size_t i = std::size_t(from * 16000); i < std::min(heard->samples.size(), std::size_t(to * 16000)); ++i)
        peak = std::max(peak, std::abs(int(heard->samples[i])));
      return peak;
    };
    QVERIFY(loudest(0.0, 0.95) < 50);
    QVERIFY(loudest(1.0, 2.0) > 2000);
  }

  void theCommandsLipSyncARecording() {
    const QString avatar = QString::fromStdString(test::sampleAvatarPath());
    const QString out = dir_.filePath("left.xml");
    auto run = test::runAvatara({"lipsync", "--avatar", avatar, "--audio", "/usr/share/sounds/alsa/Front_Left.wav", "--transcript",
                                 "Front left", "--out", out, "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(run.out).object();
    QCOMPARE(json["words"].toInt(), 2);
    QVERIFY(json["realTimeFactor"].toDouble() < 0.3);
    QVERIFY(QFile::exists(out));
    // The video of the avatar speaking it, with its sound, as long as the recording.
    const QString video = dir_.filePath("left.mp4");
    run = test::runAvatara({"say", "--avatar", avatar, "--audio", "/usr/share/sounds/alsa/Front_Left.wav", "--transcript", "Front left",
                            "--size", "160x160", "--out", video});
    QVERIFY2(run.code == 0, run.err.constData());
    QVERIFY(QFileInfo(video).size() > 1000);
    // Bad input: named, refused, nothing written.
    const QString nothing = dir_.filePath("nothing.xml");
    run = test::runAvatara({"lipsync", "--avatar", avatar, "--audio", dir_.filePath("missing.wav"), "--transcript", "x", "--out", nothing});
    QVERIFY(run.code != 0);
    QVERIFY(run.err.contains("missing.wav"));
    const QString notSound = dir_.filePath("not-sound.wav");
    QFile junk(notSound);
    QVERIFY(junk.open(QIODevice::WriteOnly));
    junk.write("this is not a recording");
    junk.close();
    run = test::runAvatara({"lipsync", "--avatar", avatar, "--audio", notSound, "--transcript", "x", "--out", nothing});
    QVERIFY(run.code != 0);
    QVERIFY2(run.err.contains("not-sound.wav") && run.err.contains("cannot read it as sound"), run.err.constData());
    QVERIFY(!QFile::exists(nothing));
    run = test::runAvatara({"lipsync", "--avatar", avatar, "--audio", dir_.path(), "--out", nothing});
    QVERIFY(run.code != 0);
    QVERIFY2(run.err.contains("a folder, not a sound file"), run.err.constData());
    QVERIFY(!QFile::exists(nothing));
    // Without a transcript: the frame classifier's visemes, no words.
    const QString classified = dir_.filePath("classified.xml");
    run = test::runAvatara({"lipsync", "--avatar", avatar, "--audio", "/usr/share/sounds/alsa/Front_Left.wav", "--out", classified, "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    QCOMPARE(QJsonDocument::fromJson(run.out).object()["words"].toInt(), 0);
    QVERIFY(QJsonDocument::fromJson(run.out).object()["visemes"].toInt() > 3);
    // Live: a JSON line per change of viseme, in time order, and how far they trailed the sound.
    run = test::runAvatara({"lipsync", "--avatar", avatar, "--live", "--audio", "/usr/share/asterisk/sounds/en_US_f_Allison/vm-mailboxfull.wav"});
    QVERIFY2(run.code == 0, run.err.constData());
    const QList<QByteArray> lines = run.out.trimmed().split('\n');
    QVERIFY(lines.size() > 10);
    double last = -1;
    bool closed = false;
    for (qsizetype i = 0; i + 1 < lines.size(); ++i) {
      const QJsonObject change = QJsonDocument::fromJson(lines[i]).object();
      QVERIFY2(change.contains("t") && change.contains("viseme"), lines[i].constData());
      QVERIFY(change["t"].toDouble() > last);
      last = change["t"].toDouble();
      closed = closed || change["viseme"].toInt() == 1;
    }
    QVERIFY(closed);  // "mail box ... more messages"
    const QJsonObject end = QJsonDocument::fromJson(lines.back()).object();
    QVERIFY2(end["worstLagMs"].toDouble() > 0 && end["worstLagMs"].toDouble() <= 200, lines.back().constData());
    // Live with the transcript: the lips close at "but", "mail" and "box", where the aligner
    // puts their b, m and b (0.765, 1.535 and 1.865 s), within 60 ms.
    run = test::runAvatara({"lipsync", "--avatar", avatar, "--live", "--audio", "/usr/share/asterisk/sounds/en_US_f_Allison/vm-mailboxfull.wav",
                            "--transcript", "Sorry, but the user's mail box can't accept more messages."});
    QVERIFY2(run.code == 0, run.err.constData());
    std::vector<double> closures;
    const QList<QByteArray> scripted = run.out.trimmed().split('\n');
    for (qsizetype i = 0; i + 1 < scripted.size(); ++i)
      if (const QJsonObject change = QJsonDocument::fromJson(scripted[i]).object(); change["viseme"].toInt() == 1)
        closures.push_back(change["t"].toDouble());
    for (const double onset : {0.765, 1.535, 1.865})
      QVERIFY2(std::any_of(closures.begin(), closures.end(), [&](double t) { return std::abs(t - onset) <= 0.06; }),
               qPrintable(QString("no closure near %1 s").arg(onset)));
    QVERIFY(QJsonDocument::fromJson(scripted.back()).object()["worstLagMs"].toDouble() <= 200);
    run = test::runAvatara({"lipsync", "--avatar", avatar, "--live", "--out", "x.xml"});
    QVERIFY(run.code != 0 && run.err.contains("--live"));
  }
};

QTEST_GUILESS_MAIN(TestRecordedSpeech)
#include "test_recorded_speech.moc"
