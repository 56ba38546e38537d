// Spoken questions in English: a visitor's recording recognised by pocketsphinx (Debian's
// acoustic model for US English) with a language model built from the recipes' own phrases, so
// the recogniser hears the desk's domain (opening hours, cards, renewals) rather than all of
// English. Mandarin is typed: Debian ships no Mandarin acoustic model.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "dialogue/recipes.h"
#include "runtime/core/result.h"
#include "runtime/speech/tts_engine.h"

namespace avatara::livehelp {

class VoiceInput {
 public:
  // Builds the language model from `recipes` (English). An error when pocketsphinx or its
  // model is missing: the server then runs without voice input and the page says so.
  static Result<std::unique_ptr<VoiceInput>> create(const dialogue::RecipeSet& recipes);
  ~VoiceInput();

  // The words heard in a mono recording (any sample rate; resampled to 16 kHz).
  Result<std::string> recognise(const speech::Speech& recording) const;

 private:
  VoiceInput();
  struct State;
  std::unique_ptr<State> state_;
};

// A WAV file's samples (PCM 8/16-bit or float, any channels, mixed to mono), or an error naming
// what is wrong with it.
Result<speech::Speech> decodeWav(const std::string& bytes);

}  // namespace avatara::livehelp
