#include "runtime/io/registry.h"

#include <algorithm>
#include <cctype>

namespace avatara::io {

std::string lowerExtension(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return extension;
}

}  // namespace avatara::io
