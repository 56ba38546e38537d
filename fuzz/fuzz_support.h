// What the fuzz targets share. Each target is one function over bytes, built two ways: as a
// libFuzzer program (clang, ASan+UBSan; `make fuzz`), and into the test build's replay of
// tests/corpus (`make test`), where AVATARA_FUZZ_ENTRY names it apart from the others.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#ifndef AVATARA_FUZZ_ENTRY
#define AVATARA_FUZZ_ENTRY LLVMFuzzerTestOneInput
#endif

namespace avatara::fuzz {

inline std::filesystem::path sourcePath(const std::string& relative) { return std::filesystem::path(AVATARA_SOURCE_DIR) / relative; }

// This process's own folder in memory (/dev/shm), for readers that take a file name.
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path folder = [] {
    std::error_code ec;
    const std::filesystem::path shm = "/dev/shm";
    const std::filesystem::path base = std::filesystem::is_directory(shm, ec) ? shm : std::filesystem::temp_directory_path(ec);
    const std::filesystem::path f = base / ("avatara-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(f, ec);
    return f;
  }();
  return folder;
}

inline std::filesystem::path writeInput(std::string_view bytes, const std::string& name) {
  const std::filesystem::path file = scratch() / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
  return file;
}

inline std::string_view bytesOf(const std::uint8_t* data, std::size_t size) { return {reinterpret_cast<const char*>(data), size}; }

// With AVATARA_FUZZ_VERBOSE set, why an input was refused: to see that seeds get past the
// first checks.
template <class R>
void note(const R& result) {
  static const bool verbose = std::getenv("AVATARA_FUZZ_VERBOSE") != nullptr;
  if (verbose && !result) std::fprintf(stderr, "refused: %s\n", result.error().message.c_str());
}

// A reader broke one of its promises (what it wrote does not read back): a finding.
[[noreturn]] inline void broken(const std::string& what) {
  std::fprintf(stderr, "invariant broken: %s\n", what.c_str());
  std::abort();
}

}  // namespace avatara::fuzz
