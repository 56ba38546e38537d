// The behaviour rules against what listeners expect (tests/data/behaviour): a head shake where
// the words negate, not on 散步 for its syllable bu4 nor on a tag question; a greeting where a
// sentence greets, not on 好 in "the weather is good" nor on "this morning"; nods on answers.
// Runs the pipeline's parse and recommend stages only: the rules need words, not sound.
#include <iostream>
#include <sstream>

#include <QtTest>

#include "fixtures/sample_files.h"
#include "fixtures/tsv.h"
#include "runtime/core/text.h"
#include "runtime/pipeline/stages.h"

using namespace avatara;

namespace {

struct Expected {
  std::string kind, word;
};

struct Sample {
  std::string sentence;
  std::vector<Expected> expected;
};

std::vector<Sample> loadSamples(const std::string& file) {
  std::vector<Sample> samples;
  for (const auto& [sentence, expected] : test::readTsv(file)) {
    Sample s{sentence, {}};
    std::istringstream items(expected);
    for (std::string item; items >> item;) {
      if (item == "-") continue;
      const auto colon = item.find(':');
      if (colon == std::string::npos) qFatal("%s: '%s' is not kind:word", file.c_str(), item.c_str());
      s.expected.push_back({item.substr(0, colon), item.substr(colon + 1)});
    }
    samples.push_back(std::move(s));
  }
  return samples;
}

// The kind a recommended behaviour is measured as, or empty for kinds not measured.
std::string kindOf(const pugi::xml_node& b) {
  const std::string_view type = b.attribute("type").value();
  if (type == "head") return b.attribute("action").value();
  if (type == "gesture") {
    const std::string_view f = b.attribute("function").value();
    if (f == "greeting" || f == "farewell") return std::string(f);
  }
  return {};
}

// Where `text` is in `sentence` (case-folded), from byte `from` on: [first, last).
std::pair<std::size_t, std::size_t> locate(const std::string& sentence, const std::string& text, std::size_t from) {
  const std::size_t at = toLower(sentence).find(toLower(text), from);
  if (at == std::string::npos) return {std::string::npos, std::string::npos};
  return {at, at + text.size()};
}

struct Score {
  std::size_t hits = 0, falseAlarms = 0, misses = 0;
  std::vector<std::string> wrong;
  double precision() const { return hits + falseAlarms ? double(hits) / double(hits + falseAlarms) : 1.0; }
  double recall() const { return hits + misses ? double(hits) / double(hits + misses) : 1.0; }
};

}  // namespace

class BehaviourRulesTest : public QObject {
  Q_OBJECT

  pipeline::StageContext context_;
  std::unique_ptr<pipeline::Pipeline> pipeline_;

  Score measure(const std::vector<Sample>& samples, const std::string& language) {
    Score score;
    for (const Sample& sample : samples) {
      auto job = pipeline_->submit(pipeline::textJob(sample.sentence, language)).get();
      if (!job) qFatal("%s", job.error().message.c_str());
      // Each word's place in the sentence, in order.
      std::map<std::string, std::pair<std::size_t, std::size_t>> place;
      std::map<std::string, std::string> textOf;
      std::size_t from = 0;
      std::vector<std::pair<std::string, std::pair<std::size_t, std::size_t>>> recommended;
      for (pugi::xml_node u : job->tree->child("performance").children("utterance")) {
        for (pugi::xml_node w : u.children("word")) {
          const auto range = locate(sample.sentence, w.attribute("text").value(), from);
          if (range.first != std::string::npos) from = range.second;
          place[w.attribute("id").value()] = range;
          textOf[w.attribute("id").value()] = w.attribute("text").value();
        }
        for (pugi::xml_node b : u.children("behaviour")) {
          const std::string kind = kindOf(b);
          if (kind.empty()) continue;
          const std::string word = b.attribute("start") ? b.attribute("start").value() : b.attribute("stroke").value();
          recommended.push_back({kind, place[word]});
        }
      }
      std::vector<bool> used(recommended.size(), false);
      std::size_t searchFrom = 0;
      for (const Expected& e : sample.expected) {
        const auto range = locate(sample.sentence, e.word, searchFrom);
        if (range.first == std::string::npos) qFatal("'%s' is not in '%s'", e.word.c_str(), sample.sentence.c_str());
        searchFrom = range.first + 1;
        bool found = false;
        for (std::size_t k = 0; k < recommended.size() && !found; ++k) {
          const auto& [kind, r] = recommended[k];
          if (used[k] || kind != e.kind || r.first >= range.second || range.first >= r.second) continue;
          used[k] = found = true;
        }
        if (found) {
          ++score.hits;
        } else {
          ++score.misses;
          score.wrong.push_back("missed " + e.kind + " on '" + e.word + "': " + sample.sentence);
        }
      }
      for (std::size_t k = 0; k < recommended.size(); ++k)
        if (!used[k]) {
          ++score.falseAlarms;
          const auto& [kind, r] = recommended[k];
          score.wrong.push_back("unexpected " + kind + " on '" +
                                (r.first == std::string::npos ? std::string("?") : sample.sentence.substr(r.first, r.second - r.first)) +
                                "': " + sample.sentence);
        }
    }
    return score;
  }

  void check(const std::string& language) {
    const auto samples = loadSamples(test::sourcePath("tests/data/behaviour/" + language + ".tsv"));
    QVERIFY(samples.size() >= 100);
    const Score s = measure(samples, language);
    std::cout << language << ": " << samples.size() << " sentences, precision " << 100.0 * s.precision() << " % (" << s.hits << " of "
              << s.hits + s.falseAlarms << "), recall " << 100.0 * s.recall() << " % (" << s.hits << " of " << s.hits + s.misses << ")\n";
    for (const auto& w : s.wrong) std::cout << "  " << w << "\n";
    QVERIFY2(s.precision() >= 0.90, QByteArray::number(100.0 * s.precision()));
    QVERIFY2(s.recall() >= 0.85, QByteArray::number(100.0 * s.recall()));
  }

 private slots:
  void initTestCase() {
    context_ = test::sampleStageContext(nullptr);
    std::vector<std::unique_ptr<pipeline::PipelineStage>> stages;
    for (const char* name : {"parse", "recommend"}) {
      auto stage = (*pipeline::StageRegistry::withBuiltins().find(name))(context_, pugi::xml_node());
      QVERIFY2(stage.ok(), stage.ok() ? "" : stage.error().message.c_str());
      stages.push_back(std::move(stage).value());
    }
    auto p = pipeline::Pipeline::fromStages(std::move(stages));
    QVERIFY(p.ok());
    pipeline_ = std::move(p).value();
  }

  void englishRulesUnderstandTheWords() { check("en"); }
  void mandarinRulesUnderstandTheWords() { check("zh"); }

  // Sentences written after the rules were tuned: what they do on text they were not fitted
  // to. Reported in docs/script.md; the floor is the precision, recall a little lower.
  void rulesHoldOnUnseenSentences() {
    for (const std::string language : {"en", "zh"}) {
      const auto samples = loadSamples(test::sourcePath("tests/data/behaviour/" + language + "-unseen.tsv"));
      const Score s = measure(samples, language);
      std::cout << language << " unseen: " << samples.size() << " sentences, precision " << 100.0 * s.precision() << " %, recall "
                << 100.0 * s.recall() << " %\n";
      for (const auto& w : s.wrong) std::cout << "  " << w << "\n";
      QVERIFY2(s.precision() >= 0.90, QByteArray::number(100.0 * s.precision()));
      QVERIFY2(s.recall() >= 0.75, QByteArray::number(100.0 * s.recall()));
    }
  }
};

QTEST_GUILESS_MAIN(BehaviourRulesTest)
#include "test_behaviour_rules.moc"
