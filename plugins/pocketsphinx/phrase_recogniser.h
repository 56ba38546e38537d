// Speech recognition constrained to a domain: pocketsphinx with Debian's US English acoustic
// model and a bigram language model estimated here from the domain's own sentences (a help
// desk's questions), with the pronunciations of its words from CMUdict. Words outside the
// domain are not heard; words of it in an order no sentence had still are (the model backs off
// to the words alone). One decoder, used by one caller at a time.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/core/result.h"

namespace avatara::plugins {

class PhraseRecogniser {
 public:
  // `sentences`: lower-case words separated by spaces. Words CMUdict lacks are left out.
  static Result<std::unique_ptr<PhraseRecogniser>> create(const std::vector<std::string>& sentences);
  ~PhraseRecogniser();

  // The words heard in 16 kHz mono samples, lower case, separated by spaces ("" for silence).
  Result<std::string> recognise(const std::vector<std::int16_t>& samples16k);

 private:
  PhraseRecogniser();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace avatara::plugins
