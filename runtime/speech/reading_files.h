// The files a language's script is read aloud with (`<reading>` in the avatar description).
// For Mandarin: `readings` gives tone-numbered pinyin for characters and phrases (Rime Terra
// Pinyin), `words` a word list with frequencies that segments text into words and settles which
// reading a character takes in a word (Rime Pinyin Simp). `words` may be empty.
#pragma once

#include <filesystem>

namespace avatara::speech {

struct ReadingFiles {
  std::filesystem::path readings;
  std::filesystem::path words;
};

}  // namespace avatara::speech
