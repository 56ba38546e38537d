#include "plugins/pocketsphinx/phrase_recogniser.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <pocketsphinx.h>

namespace avatara::plugins {

namespace fs = std::filesystem;

namespace {

constexpr const char* kModel = "/usr/share/pocketsphinx/model/en-us/en-us";
constexpr const char* kDictionary = "/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict";
// Absolute discounting of the bigram counts: what is taken from the seen pairs goes to the
// words alone (the back-off), so any order of the domain's words can be heard.
constexpr double kDiscount = 0.5;

std::vector<std::string> words(const std::string& sentence) {
  std::istringstream in(sentence);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace

struct PhraseRecogniser::Impl {
  ps_decoder_t* decoder = nullptr;
  cmd_ln_t* config = nullptr;
  fs::path dictionary, model;
  ~Impl() {
    if (decoder) ps_free(decoder);
    if (config) cmd_ln_free_r(config);
    std::error_code ignored;
    if (!dictionary.empty()) fs::remove(dictionary, ignored);
    if (!model.empty()) fs::remove(model, ignored);
  }
};

PhraseRecogniser::PhraseRecogniser() : impl_(std::make_unique<Impl>()) {}
PhraseRecogniser::~PhraseRecogniser() = default;

Result<std::unique_ptr<PhraseRecogniser>> PhraseRecogniser::create(const std::vector<std::string>& sentences) {
  std::unique_ptr<PhraseRecogniser> recogniser(new PhraseRecogniser());
  Impl& impl = *recogniser->impl_;
  // Pronunciations of the words the sentences use (variants too).
  std::set<std::string> wanted;
  for (const std::string& s : sentences)
    for (const std::string& w : words(s)) wanted.insert(w);
  std::map<std::string, std::vector<std::string>> pronunciations;
  std::ifstream in(kDictionary);
  if (!in) return Error{std::string(kDictionary) + ": cannot be read (Debian's pocketsphinx-en-us installs it)"};
  for (std::string line; std::getline(in, line);) {
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) continue;
    std::string word = line.substr(0, space);
    const std::size_t paren = word.find('(');
    const std::string base = paren == std::string::npos ? word : word.substr(0, paren);
    if (wanted.count(base)) pronunciations[base].push_back(line);
  }
  if (pronunciations.empty()) return Error{"none of the domain's words is in CMUdict"};

  // Counts over sentences of known words only, bounded by <s> and </s>.
  std::map<std::string, double> unigrams;
  std::map<std::string, std::map<std::string, double>> bigrams;
  double total = 0;
  for (const std::string& s : sentences) {
    std::vector<std::string> sentence{"<s>"};
    for (const std::string& w : words(s))
      if (pronunciations.count(w)) sentence.push_back(w);
    if (sentence.size() == 1) continue;
    sentence.push_back("</s>");
    for (std::size_t i = 0; i < sentence.size(); ++i) {
      unigrams[sentence[i]] += 1;
      total += 1;
      if (i + 1 < sentence.size()) bigrams[sentence[i]][sentence[i + 1]] += 1;
    }
  }
  // Every word of the dictionary part at least once, so a word only a slot lists is heard.
  for (const auto& [w, _] : pronunciations)
    if (!unigrams.count(w)) unigrams[w] = 1, total += 1;
  const double types = double(unigrams.size());
  std::map<std::string, double> unigram;  // add-one estimates
  for (const auto& [w, c] : unigrams) unigram[w] = (c + 1.0) / (total + types);

  std::ostringstream arpa;
  std::size_t pairCount = 0;
  for (const auto& [_, following] : bigrams) pairCount += following.size();
  arpa << "\\data\\\nngram 1=" << unigrams.size() << "\nngram 2=" << pairCount << "\n\n\\1-grams:\n";
  for (const auto& [w, p] : unigram) {
    double backoff = 0.0;
    if (auto b = bigrams.find(w); b != bigrams.end()) {
      double seen = 0, seenUnigram = 0;
      for (const auto& [next, c] : b->second) seen += c, seenUnigram += unigram[next];
      const double left = kDiscount * double(b->second.size()) / seen;  // the mass taken from the seen pairs
      backoff = std::log10(left / std::max(1e-9, 1.0 - seenUnigram));
    }
    arpa << std::log10(w == "<s>" ? 1e-99 : p) << " " << w << " " << backoff << "\n";
  }
  arpa << "\n\\2-grams:\n";
  for (const auto& [w, following] : bigrams) {
    double seen = 0;
    for (const auto& [next, c] : following) seen += c;
    for (const auto& [next, c] : following) arpa << std::log10((c - kDiscount) / seen) << " " << w << " " << next << "\n";
  }
  arpa << "\n\\end\\\n";

  const std::string stem = "avatara-phrases-" + std::to_string(::getpid()) + "-" + std::to_string(reinterpret_cast<std::uintptr_t>(&impl));
  impl.dictionary = fs::temp_directory_path() / (stem + ".dict");
  impl.model = fs::temp_directory_path() / (stem + ".arpa");
  {
    std::ofstream dict(impl.dictionary);
    for (const auto& [w, lines] : pronunciations)
      for (const std::string& l : lines) dict << l << "\n";
    std::ofstream(impl.model) << arpa.str();
  }
  impl.config = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", kModel, "-dict", impl.dictionary.c_str(), "-lm", impl.model.c_str(),
                            "-logfn", "/dev/null", nullptr);
  if (!impl.config) return Error{"pocketsphinx refused its configuration"};
  impl.decoder = ps_init(impl.config);
  if (!impl.decoder) return Error{std::string("pocketsphinx cannot load the acoustic model ") + kModel + " with the domain's language model"};
  return recogniser;
}

Result<std::string> PhraseRecogniser::recognise(const std::vector<std::int16_t>& samples16k) {
  Impl& impl = *impl_;
  if (ps_start_utt(impl.decoder) < 0) return Error{"pocketsphinx cannot start decoding"};
  ps_process_raw(impl.decoder, samples16k.data(), samples16k.size(), FALSE, TRUE);
  ps_end_utt(impl.decoder);
  std::int32_t score = 0;
  const char* hyp = ps_get_hyp(impl.decoder, &score);
  return std::string(hyp ? hyp : "");
}

}  // namespace avatara::plugins
