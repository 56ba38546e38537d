// Reading Chinese text aloud: measured against hand-checked standard readings of common words
// and sentences (tests/data/mandarin), with the reading the avatar uses and two simpler ones it
// is compared with in docs/speech.md; and the rules of tone and number one by one.
#include <iostream>
#include <sstream>

#include <QtTest>

#include "plugins/opencc/opencc_scripts.h"
#include "runtime/speech/mandarin_numbers.h"
#include "runtime/speech/mandarin_reader.h"
#include "fixtures/tsv.h"
#include "test_support.h"

using namespace avatara;

namespace {

struct Sample {
  std::string text;
  std::vector<std::vector<std::string>> syllables;  // each syllable's accepted readings
};

std::vector<Sample> loadSamples(const std::string& file) {
  std::vector<Sample> samples;
  for (const auto& [text, reading] : test::readTsv(file)) {
    Sample s{text, {}};
    std::istringstream syllables(reading);
    for (std::string syllable; syllables >> syllable;) {
      std::vector<std::string> accepted;
      std::istringstream alternatives(syllable);
      for (std::string a; std::getline(alternatives, a, '|');) accepted.push_back(a);
      s.syllables.push_back(accepted);  // "dao5|dao4"
    }
    samples.push_back(std::move(s));
  }
  return samples;
}

std::vector<std::string> syllablesOf(const std::string& pinyin) {
  std::vector<std::string> out;
  std::istringstream in(pinyin);
  for (std::string s; in >> s;) {
    while (!s.empty() && std::ispunct(static_cast<unsigned char>(s.back()))) s.pop_back();
    if (!s.empty()) out.push_back(s);
  }
  return out;
}

// Syllables read right, aligned by edit distance so that a dropped or extra syllable costs one
// and does not shift every syllable after it.
std::size_t correctSyllables(const Sample& expected, const std::vector<std::string>& read) {
  const std::size_t n = expected.syllables.size(), m = read.size();
  std::vector<std::vector<std::size_t>> best(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const auto& accepted = expected.syllables[i - 1];
      const bool same = std::find(accepted.begin(), accepted.end(), read[j - 1]) != accepted.end();
      best[i][j] = std::max({best[i - 1][j], best[i][j - 1], best[i - 1][j - 1] + (same ? 1 : 0)});
    }
  return best[n][m];
}

struct Score {
  std::size_t correct = 0, total = 0;
  std::vector<std::string> mistakes;
  double accuracy() const { return total ? double(correct) / double(total) : 0.0; }
};

Score score(const speech::MandarinReader& reader, const std::vector<Sample>& samples) {
  Score s;
  for (const Sample& sample : samples) {
    const std::string pinyin = reader.read(sample.text).pinyin();
    const std::size_t correct = correctSyllables(sample, syllablesOf(pinyin));
    s.correct += correct;
    s.total += sample.syllables.size();
    if (correct < sample.syllables.size()) s.mistakes.push_back(sample.text + ": " + pinyin);
  }
  return s;
}

}  // namespace

class MandarinTest : public QObject {
  Q_OBJECT

  std::shared_ptr<const speech::ScriptConverter> scripts_;
  speech::ReadingFiles files_;
  std::vector<Sample> words_, sentences_;

  speech::MandarinReader reader(bool convert, bool words) {
    speech::ReadingFiles files = files_;
    if (!words) files.words.clear();
    auto r = speech::MandarinReader::load(files, convert ? scripts_ : nullptr);
    if (!r) qFatal("%s", r.error().message.c_str());
    return std::move(*r);
  }

 private slots:
  void initTestCase() {
    auto scripts = plugins::OpenccScripts::create();
    QVERIFY2(scripts.ok(), scripts.ok() ? "" : scripts.error().message.c_str());
    scripts_ = *scripts;
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY(avatar.ok());
    files_ = avatar->readings().at("zh");
    QVERIFY(!files_.words.empty());
    words_ = loadSamples(test::sourcePath("tests/data/mandarin/words.tsv"));
    sentences_ = loadSamples(test::sourcePath("tests/data/mandarin/sentences.tsv"));
    QVERIFY(words_.size() >= 300);
    QVERIFY(sentences_.size() >= 50);
  }

  // The figures docs/speech.md reports, and the floor: the avatar's reading gets at least 98 %
  // of the syllables right in words and in sentences.
  void syllablesAreReadAsSpeakersSayThem() {
    struct Candidate {
      const char* name;
      bool convert, words;
    };
    const Candidate candidates[] = {{"Terra Pinyin alone", false, false},
                                    {"OpenCC s2t + Terra Pinyin", true, false},
                                    {"OpenCC + Terra Pinyin + Pinyin Simp words (the avatar's)", true, true}};
    Score words, sentences;
    for (const Candidate& c : candidates) {
      const speech::MandarinReader r = reader(c.convert, c.words);
      words = score(r, words_);
      sentences = score(r, sentences_);
      std::cout << c.name << ": words " << words.correct << "/" << words.total << " = " << 100.0 * words.accuracy() << " %, sentences "
                << sentences.correct << "/" << sentences.total << " = " << 100.0 * sentences.accuracy() << " %\n";
    }
    for (const auto& m : words.mistakes) std::cout << "  word: " << m << "\n";
    for (const auto& m : sentences.mistakes) std::cout << "  sentence: " << m << "\n";
    QVERIFY2(words.accuracy() >= 0.98, QByteArray::number(100.0 * words.accuracy()));
    QVERIFY2(sentences.accuracy() >= 0.98, QByteArray::number(100.0 * sentences.accuracy()));
  }

  void wordsKeepTheirCharacters() {
    const auto reading = reader(true, true).read("今天天气很好，我们一起去公园散步吧。");
    std::vector<std::string> words;
    for (const auto& t : reading.tokens)
      if (t.kind == speech::ReadToken::Kind::Word) words.push_back(t.text + "=" + t.pinyin);
    // Words as the word list has them: 很好 and 一起去 are set phrases there.
    const std::vector<std::string> expected = {"今天=jin1 tian1", "天气=tian1 qi4", "很好=hen3 hao3", "我们=wo3 men5",
                                               "一起去=yi4 qi3 qu4", "公园=gong1 yuan2", "散步=san4 bu4", "吧=ba5"};
    QCOMPARE(words, expected);
    QCOMPARE(reading.pinyin(), std::string("jin1 tian1 tian1 qi4 hen3 hao3, wo3 men5 yi4 qi3 qu4 gong1 yuan2 san4 bu4 ba5."));
  }

  void anUnreadableCharacterIsNamedWhereItIs() {
    // U+2A6D6 is in CJK extension B, which no reading dictionary here covers.
    const std::string text = "你好\xF0\xAA\x9B\x96吗";
    const auto reading = reader(true, true).read(text);
    QCOMPARE(reading.unread.size(), std::size_t(1));
    QCOMPARE(reading.unread[0].character, std::string("\xF0\xAA\x9B\x96"));
    QCOMPARE(reading.unread[0].offset, std::size_t(6));
    QCOMPARE(reading.pinyin(), std::string("ni3 hao3 ma5"));
  }

  void yiAndBuChangeTheirToneBeforeTheNext() {
    const speech::MandarinReader r = reader(true, true);
    QCOMPARE(r.read("一天").pinyin(), std::string("yi4 tian1"));
    QCOMPARE(r.read("一次").pinyin(), std::string("yi2 ci4"));
    QCOMPARE(r.read("第一课").pinyin(), std::string("di4 yi1 ke4"));
    QCOMPARE(r.read("一二三").pinyin(), std::string("yi1 er4 san1"));
    QCOMPARE(r.read("不去").pinyin(), std::string("bu2 qu4"));
    QCOMPARE(r.read("不来").pinyin(), std::string("bu4 lai2"));
    QCOMPARE(r.read("去不去").pinyin(), std::string("qu4 bu5 qu4"));
    QCOMPARE(r.read("说说").pinyin(), std::string("shuo1 shuo5"));
    QCOMPARE(r.read("天天").pinyin(), std::string("tian1 tian1"));
  }

  void numbersAreReadAsAmountsOrDigits() {
    QCOMPARE(speech::chineseAmount(0), std::string("零"));
    QCOMPARE(speech::chineseAmount(10), std::string("十"));
    QCOMPARE(speech::chineseAmount(15), std::string("十五"));
    QCOMPARE(speech::chineseAmount(20), std::string("二十"));
    QCOMPARE(speech::chineseAmount(105), std::string("一百零五"));
    QCOMPARE(speech::chineseAmount(1005), std::string("一千零五"));
    QCOMPARE(speech::chineseAmount(2000), std::string("两千"));
    QCOMPARE(speech::chineseAmount(10005), std::string("一万零五"));
    QCOMPARE(speech::chineseAmount(110000), std::string("十一万"));
    QCOMPARE(speech::chineseAmount(300000012), std::string("三亿零一十二"));
    const speech::MandarinReader r = reader(true, true);
    QCOMPARE(r.read("2024年").pinyin(), std::string("er4 ling2 er4 si4 nian2"));
    QCOMPARE(r.read("3.5").pinyin(), std::string("san1 dian3 wu3"));
    QCOMPARE(r.read("50%").pinyin(), std::string("bai3 fen1 zhi1 wu3 shi2"));
    QCOMPARE(r.read("电话110").pinyin(), std::string("dian4 hua4 yi4 bai3 yi1 shi2"));
    QCOMPARE(r.read("电话010-6512").pinyin(), std::string("dian4 hua4 ling2 yao1 ling2 liu4 wu3 yao1 er4"));
    QCOMPARE(r.read("他有2个").pinyin(), std::string("ta1 you3 liang3 ge4"));
    QCOMPARE(r.read("2号").pinyin(), std::string("er4 hao4"));
    // Longer than any amount (9999万亿): digit by digit, with a fraction or a percent too (it
    // threw out of the reader, found by fuzzing).
    QCOMPARE(r.read("12345678901234567890.5").pinyin(),
             std::string("yao1 er4 san1 si4 wu3 liu4 qi1 ba1 jiu3 ling2 yao1 er4 san1 si4 wu3 liu4 qi1 ba1 jiu3 ling2 dian3 wu3"));
    QVERIFY(!r.read("99999999999999999999%").pinyin().empty());
  }
};

QTEST_GUILESS_MAIN(MandarinTest)
#include "test_mandarin.moc"
