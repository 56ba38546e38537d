#include "plugins/opencc/opencc_scripts.h"

#include <mutex>

#include <opencc/SimpleConverter.hpp>

namespace avatara::plugins {

// OpenCC's converters are not documented as safe to share between threads; the pipeline's
// parse stage and the editor may read at once, so each conversion holds the lock.
struct OpenccScripts::Converters {
  opencc::SimpleConverter toTraditional{"s2t.json"};
  opencc::SimpleConverter toSimplified{"t2s.json"};
  std::mutex lock;
};

OpenccScripts::OpenccScripts(std::unique_ptr<Converters> converters) : converters_(std::move(converters)) {}
OpenccScripts::~OpenccScripts() = default;

Result<std::shared_ptr<const OpenccScripts>> OpenccScripts::create() {
  try {
    return std::shared_ptr<const OpenccScripts>(new OpenccScripts(std::make_unique<Converters>()));
  } catch (const std::exception& e) {
    return Error{std::string("cannot open OpenCC's s2t/t2s conversions (Debian: libopencc1.1, libopencc-data): ") + e.what()};
  }
}

std::string OpenccScripts::toTraditional(std::string_view utf8) const {
  std::lock_guard hold(converters_->lock);
  return converters_->toTraditional.Convert(utf8.data(), utf8.size());
}

std::string OpenccScripts::toSimplified(std::string_view utf8) const {
  std::lock_guard hold(converters_->lock);
  return converters_->toSimplified.Convert(utf8.data(), utf8.size());
}

}  // namespace avatara::plugins
