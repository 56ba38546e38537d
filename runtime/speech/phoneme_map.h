// A language's phoneme → viseme map (samples/speech/phonemes_*.xml): every mnemonic the TTS can
// emit for the language names one of the 20 visemes of the paper's Table 1.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "runtime/core/result.h"

namespace avatara::speech {

inline constexpr int kNeutralViseme = 20;

struct PhonemeMap {
  std::string language;
  std::string voice;
  std::map<std::string, int> visemes;

  std::optional<int> visemeOf(const std::string& phoneme) const;
};

Result<PhonemeMap> loadPhonemeMap(const std::filesystem::path& file);

}  // namespace avatara::speech
