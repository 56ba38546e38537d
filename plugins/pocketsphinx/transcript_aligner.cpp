#include "plugins/pocketsphinx/transcript_aligner.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <pocketsphinx.h>

#include "runtime/core/limits.h"
#include "runtime/core/text.h"

namespace avatara::plugins {

namespace fs = std::filesystem;

namespace {

// Where Debian's pocketsphinx-en-us puts the model.
constexpr const char* kModel = "/usr/share/pocketsphinx/model/en-us/en-us";
constexpr const char* kDictionary = "/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict";

// A word as the dictionary spells it: lowercase, without the punctuation around it.
std::string dictionaryForm(const std::string& token) {
  std::string out;
  for (char c : token)
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '\'') out += char(std::tolower(static_cast<unsigned char>(c)));
  while (!out.empty() && out.front() == '\'') out.erase(out.begin());
  while (!out.empty() && out.back() == '\'') out.pop_back();
  return out;
}

}  // namespace

struct TranscriptAligner::Impl {
  ps_decoder_t* decoder = nullptr;
  cmd_ln_t* config = nullptr;
  std::map<std::string, std::vector<std::vector<std::string>>> pronunciations;  // word → its variants
  Pronouncer pronounce;
  fs::path scratch;
  std::size_t added = 0;  // phone-words given to the decoder so far
  std::map<std::string, bool> known;  // phone-words it has

  ~Impl() {
    if (decoder) ps_free(decoder);
    if (config) cmd_ln_free_r(config);
    std::error_code ec;
    if (!scratch.empty()) fs::remove(scratch, ec);
  }
};

TranscriptAligner::~TranscriptAligner() = default;

Result<std::unique_ptr<TranscriptAligner>> TranscriptAligner::create(Pronouncer pronounce) {
  std::error_code ec;
  if (!fs::is_directory(kModel, ec) || !fs::is_regular_file(kDictionary, ec))
    return Error{std::string("the English acoustic model is not installed (") + kModel + "; Debian's pocketsphinx-en-us)"};
  std::unique_ptr<TranscriptAligner> aligner(new TranscriptAligner());
  auto impl = std::make_unique<Impl>();
  impl->pronounce = std::move(pronounce);
  // The dictionary, read once: "word P H O N", variants as "word(2) ...".
  std::ifstream in(kDictionary);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string word;
    if (!(fields >> word)) continue;
    if (const std::size_t paren = word.find('('); paren != std::string::npos) word.erase(paren);
    std::vector<std::string> phones;
    for (std::string p; fields >> p;) phones.push_back(p);
    if (!phones.empty()) impl->pronunciations[word].push_back(std::move(phones));
  }
  if (impl->pronunciations.empty()) return Error{std::string(kDictionary) + ": no pronunciations in it"};
  // The decoder starts with one entry of its own; every alignment adds the phone-words it needs.
  impl->scratch = fs::temp_directory_path() / ("avatara-align-" + std::to_string(::getpid()) + "-" +
                                               std::to_string(reinterpret_cast<std::uintptr_t>(impl.get())) + ".dict");
  std::ofstream(impl->scratch) << "p_sil SIL\n";
  impl->config = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", kModel, "-dict", impl->scratch.c_str(), "-logfn", "/dev/null",
                             "-beam", "1e-80", "-pbeam", "1e-80", "-wbeam", "1e-60",
                             // Every frame kept: dropping what the voice detector calls silence would shift the times.
                             "-remove_silence", "no", "-frate", "200", nullptr);
  if (!impl->config) return Error{"pocketsphinx refused its configuration"};
  impl->decoder = ps_init(impl->config);
  if (!impl->decoder) return Error{std::string("pocketsphinx cannot load the acoustic model ") + kModel};
  aligner->impl_ = std::move(impl);
  return aligner;
}

std::vector<std::string> TranscriptAligner::phonesOfEspeak(const std::vector<std::string>& mnemonics) {
  static const std::map<std::string, std::string> table = {
      {"b", "B"},        {"p", "P"},      {"m", "M"},       {"m-", "M"},     {"f", "F"},      {"v", "V"},
      {"d", "D"},        {"t", "T"},      {"n", "N"},       {"n-", "N"},     {"t#", "T"},     {"d#", "D"},
      {"l", "L"},        {"@L", "AH L"},  {"l/", "L"},      {"l#", "L"},     {"h", "HH"},     {"k", "K"},
      {"g", "G"},        {"N", "NG"},     {"x", "K"},       {"T", "TH"},     {"D", "DH"},     {"Z", "ZH"},
      {"tS", "CH"},      {"S", "SH"},     {"r", "R"},       {"r-", "R"},     {"*", "D"},      {"z", "Z"},
      {"s", "S"},        {"A:", "AA"},    {"aa", "AE"},     {"A@", "AA R"},  {"0", "AA"},     {"A#", "AA"},
      {"eI", "EY"},      {"O:", "AO"},    {"O@", "AO R"},   {"o@", "AO R"},  {"aU", "AW"},    {"aU@", "AW ER"},
      {"OI", "OY"},      {"aI", "AY"},    {"aI@", "AY ER"}, {"aI3", "AY ER"}, {"U", "UH"},    {"U@", "UH R"},
      {"oU", "OW"},      {"oU#", "OW"},   {"O", "AO"},      {"E", "EH"},     {"e", "EH"},     {"e@", "EH R"},
      {"e#", "EH"},      {"a", "AE"},     {"a#", "AE"},     {"@", "AH"},     {"@2", "AH"},    {"@5", "AH"},
      {"V", "AH"},       {"3", "ER"},     {"3:", "ER"},     {"@r", "ER"},    {"j", "Y"},      {"i:", "IY"},
      {"i", "IY"},       {"I", "IH"},     {"I2", "IH"},     {"I#", "IH"},    {"i@", "IY AH"}, {"i@3", "IY ER"},
      {"w", "W"},        {"u:", "UW"},    {"u", "UW"},      {"dZ", "JH"}};
  std::vector<std::string> out;
  for (const std::string& m : mnemonics)
    if (auto it = table.find(m); it != table.end()) {
      std::istringstream phones(it->second);
      for (std::string p; phones >> p;) out.push_back(p);
    }
  return out;
}

// A word's pronunciations: the dictionary's variants, or the callback's one; none when neither knows it.
std::vector<std::vector<std::string>> TranscriptAligner::variantsOf(const std::string& word) const {
  if (auto it = impl_->pronunciations.find(word); it != impl_->pronunciations.end()) return it->second;
  if (impl_->pronounce)
    if (auto phones = phonesOfEspeak(impl_->pronounce(word)); !phones.empty()) return {std::move(phones)};
  return {};
}

Result<std::vector<std::vector<std::string>>> TranscriptAligner::pronounce(const std::string& transcript) const {
  std::vector<std::vector<std::string>> out;
  std::istringstream tokens(transcript);
  for (std::string token; tokens >> token;) {
    const std::string word = dictionaryForm(token);
    if (word.empty()) continue;
    auto variants = variantsOf(word);
    if (variants.empty()) return Error{"the transcript's word '" + token + "' is not in the dictionary and has no pronunciation"};
    out.push_back(std::move(variants.front()));
  }
  if (out.empty()) return Error{"the transcript has no words"};
  return out;
}

Result<Alignment> TranscriptAligner::align(std::span<const std::int16_t> samples, const std::string& transcript) {
  // Every phone first; where that finds no path through the sound (phones said faster than
  // the model's three frames allow), with phones that may be skipped.
  auto strict = alignWith(samples, transcript, false);
  if (strict) return strict;
  auto relaxed = alignWith(samples, transcript, true);
  if (relaxed) return relaxed;
  return strict.error();
}

Result<Alignment> TranscriptAligner::alignWith(std::span<const std::int16_t> samples, const std::string& transcript, bool relaxed) {
  Impl& impl = *impl_;
  Alignment out;
  // The grammar: the words in order, each one of its pronunciations, every phone a word of its
  // own named by its place and sound ("w3v1p2_AH": word 3, variant 1, phone 2) so the result
  // says which.
  std::string rule;
  std::map<std::string, std::pair<std::size_t, std::string>> phoneWords;  // name → (word, phone)
  std::istringstream tokens(transcript);
  for (std::string token; tokens >> token;) {
    const std::string word = dictionaryForm(token);
    if (word.empty()) continue;
    const std::vector<std::vector<std::string>> variants = variantsOf(word);
    if (variants.empty())
      return Error{"the transcript's word '" + token + "' is not in the dictionary and has no pronunciation"};
    const std::size_t w = out.words.size();
    out.words.push_back({token, 0, 0});
    std::string alternatives;
    for (std::size_t v = 0; v < variants.size() && v < 4; ++v) {
      std::string sequence;
      for (std::size_t p = 0; p < variants[v].size(); ++p) {
        // The phone in the name too: the decoder keeps the words of earlier alignments.
        const std::string name = "w" + std::to_string(w) + "v" + std::to_string(v) + "p" + std::to_string(p) + "_" + variants[v][p];
        phoneWords[name] = {w, variants[v][p]};
        // Relaxed: a phone may be skipped (pocketsphinx's phones last at least three 10 ms
        // frames; quick speech says some in less).
        sequence += relaxed ? " [" + name + "]" : " " + name;
      }
      alternatives += (alternatives.empty() ? "" : " |") + sequence;
    }
    rule += " (" + alternatives + " )";
  }
  if (out.words.empty()) return Error{"the transcript has no words"};
  // One grammar for the whole recording: past a sentence's worth of words the search grows
  // beyond what a forced alignment needs (cut the recording; docs/limits.md).
  if (out.words.size() > limits::kMaxWordsPerSentence)
    return Error{"the transcript has " + std::to_string(out.words.size()) + " words; a recording is aligned with at most " +
                 std::to_string(limits::kMaxWordsPerSentence) + " (cut it into parts; docs/limits.md)"};
  std::size_t left = phoneWords.size();
  for (const auto& [name, what] : phoneWords) {
    --left;
    if (impl.known.count(name)) continue;
    // Updating the search after each word costs; only after the last one.
    if (ps_add_word(impl.decoder, name.c_str(), what.second.c_str(), left == 0 ? TRUE : FALSE) < 0)
      return Error{"pocketsphinx cannot add the phone " + what.second};
    impl.known[name] = true;
  }
  const std::string jsgf = "#JSGF V1.0;\ngrammar transcript;\npublic <utterance> =" + rule + " ;\n";
  if (ps_set_jsgf_string(impl.decoder, "transcript", jsgf.c_str()) != 0) return Error{"pocketsphinx refused the transcript's grammar"};
  if (ps_set_search(impl.decoder, "transcript") != 0) return Error{"pocketsphinx cannot search the transcript's grammar"};
  if (ps_start_utt(impl.decoder) < 0) return Error{"pocketsphinx cannot start decoding"};
  ps_process_raw(impl.decoder, samples.data(), samples.size(), FALSE, TRUE);
  ps_end_utt(impl.decoder);
  std::int32_t score = 0;
  if (!ps_get_hyp(impl.decoder, &score))
    return Error{"the sound cannot be aligned with the transcript (it seems to say something else, or nothing)"};
  // 200 frames a second rather than the model's 100: a phone's three HMM states then fit in
  // 15 ms, as quick speech says them (at 100 a second, a sentence said at espeak-ng's pace found
  // no path through the grammar).
  constexpr double kFrame = 0.005;
  std::vector<bool> seen(out.words.size(), false);
  for (ps_seg_t* seg = ps_seg_iter(impl.decoder); seg; seg = ps_seg_next(seg)) {
    const char* name = ps_seg_word(seg);
    int first = 0, last = 0;
    ps_seg_frames(seg, &first, &last);
    auto it = phoneWords.find(name);
    if (it == phoneWords.end()) continue;  // silence, breath, noise
    const auto [w, phone] = it->second;
    const double start = first * kFrame, end = (last + 1) * kFrame;
    out.phones.push_back({phone, start, end, w});
    if (!seen[w]) out.words[w].start = start, seen[w] = true;
    out.words[w].end = end;
  }
  if (out.phones.empty()) return Error{"the sound cannot be aligned with the transcript"};
  return out;
}

}  // namespace avatara::plugins
