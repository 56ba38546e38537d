// A rendered picture in memory: 8-bit RGBA, rows top to bottom. Kept free of Qt so that
// callers of the renderer (the CLI, tests, benchmarks) need no Qt headers.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "runtime/core/result.h"

namespace avatara::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

// Writes a PNG atomically (a temporary file renamed into place), so a failed write never
// leaves a truncated picture behind.
Status writePng(const Image& image, const std::filesystem::path& file);

}  // namespace avatara::render
