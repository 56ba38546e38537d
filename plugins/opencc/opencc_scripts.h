// speech::ScriptConverter through OpenCC (Debian libopencc): its phrase-aware s2t and t2s
// configurations, from OpenCC's own data folder.
#pragma once

#include <memory>

#include "runtime/core/result.h"
#include "runtime/speech/script_converter.h"

namespace avatara::plugins {

class OpenccScripts final : public speech::ScriptConverter {
 public:
  // Fails when OpenCC's configurations or dictionaries cannot be opened.
  static Result<std::shared_ptr<const OpenccScripts>> create();
  ~OpenccScripts() override;

  std::string toTraditional(std::string_view utf8) const override;
  std::string toSimplified(std::string_view utf8) const override;

 private:
  struct Converters;
  explicit OpenccScripts(std::unique_ptr<Converters> converters);
  std::unique_ptr<Converters> converters_;
};

}  // namespace avatara::plugins
