// Recorded English speech aligned with its transcript by pocketsphinx (CMU Sphinx, Debian's
// libpocketsphinx and the pocketsphinx-en-us acoustic model): every phone of the words is made
// a word of its own in a grammar that allows only the transcript, in order (with the model's
// silences and fillers between), so decoding it gives each phone's start and end — a forced
// alignment at 10 ms frames. Pronunciations come from the model's dictionary (cmudict); a word
// it lacks is pronounced by a callback (espeak-ng's phonemes, mapped to the model's phones).
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "runtime/core/result.h"

namespace avatara::plugins {

struct AlignedWord {
  std::string text;  // as the transcript writes it
  double start = 0, end = 0;
};

struct AlignedPhone {
  std::string phone;  // the model's phone set: ARPAbet without stress (AA, B, CH, ...)
  double start = 0, end = 0;
  std::size_t word = 0;  // index into the words
};

struct Alignment {
  std::vector<AlignedWord> words;
  std::vector<AlignedPhone> phones;
};

// espeak-ng's phoneme mnemonics of a word, for words the dictionary lacks.
using Pronouncer = std::function<std::vector<std::string>(const std::string& word)>;

class TranscriptAligner {
 public:
  // Fails when the acoustic model or dictionary cannot be found or loaded.
  static Result<std::unique_ptr<TranscriptAligner>> create(Pronouncer pronounce = {});
  ~TranscriptAligner();

  // `samples`: mono, 16 kHz. An error when a word has no pronunciation or the sound cannot be
  // aligned with the transcript (it says something else, or nothing).
  Result<Alignment> align(std::span<const std::int16_t> samples, const std::string& transcript);

  // Each word's phones (the dictionary's first pronunciation, or the callback's), in order, as
  // align() would look for them: for lip-syncing a voice live against its script
  // (speech::ScriptDecoder). An error names a word without a pronunciation.
  Result<std::vector<std::vector<std::string>>> pronounce(const std::string& transcript) const;

  // espeak-ng mnemonics → the model's phones ("tS" → CH; "aI@" → AY ER); unknown ones are dropped.
  static std::vector<std::string> phonesOfEspeak(const std::vector<std::string>& mnemonics);

 private:
  TranscriptAligner() = default;
  Result<Alignment> alignWith(std::span<const std::int16_t> samples, const std::string& transcript, bool relaxed);
  std::vector<std::vector<std::string>> variantsOf(const std::string& word) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace avatara::plugins
