#include "render/frame_sink.h"

#include <cstdio>

#include <unistd.h>

namespace avatara::render {

namespace {

// Frames go to a hidden folder beside the target and move into place when the last is
// written: a failed or killed run leaves no folder of half the frames under the final name.
class PngFolder final : public FrameSink {
 public:
  PngFolder(std::filesystem::path folder, std::filesystem::path partial) : folder_(std::move(folder)), partial_(std::move(partial)) {}
  ~PngFolder() override {
    std::error_code ignored;
    if (!partial_.empty()) std::filesystem::remove_all(partial_, ignored);
  }

  Status write(const Image& frame) override {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", next_++);
    return writePng(frame, partial_ / name);
  }
  Status finish() override {
    std::error_code ec;
    // A folder that is not there, or empty, is replaced whole (rename takes an empty folder's
    // place); into one holding other files the frames move one by one.
    if (!std::filesystem::exists(folder_, ec) || std::filesystem::is_empty(folder_, ec)) {
      std::filesystem::remove(folder_, ec);
      std::filesystem::rename(partial_, folder_, ec);
      if (ec) return errorAt(folder_.string(), "cannot move the frames into place: " + ec.message());
      partial_.clear();
      return success();
    }
    for (const auto& entry : std::filesystem::directory_iterator(partial_, ec)) {
      std::filesystem::rename(entry.path(), folder_ / entry.path().filename(), ec);
      if (ec) return errorAt(folder_.string(), "cannot move the frames into place: " + ec.message());
    }
    return success();
  }

 private:
  std::filesystem::path folder_, partial_;
  std::size_t next_ = 0;
};

}  // namespace

Result<std::unique_ptr<FrameSink>> pngFolder(const std::filesystem::path& requested) {
  std::error_code ec;
  std::filesystem::path folder = std::filesystem::absolute(requested, ec).lexically_normal();
  if (!folder.has_filename()) folder = folder.parent_path();  // "out/frames/"
  if (std::filesystem::exists(folder, ec) && !std::filesystem::is_directory(folder, ec))
    return errorAt(requested.string(), "exists and is not a folder; not replaced");
  const std::filesystem::path parent = folder.parent_path();
  std::filesystem::create_directories(parent, ec);
  if (ec) return errorAt(parent.string(), "cannot create the folder: " + ec.message());
  char tag[32];
  std::snprintf(tag, sizeof tag, ".partial-%d", int(::getpid()));
  const std::filesystem::path partial = parent / ("." + folder.filename().string() + tag);
  std::filesystem::remove_all(partial, ec);
  std::filesystem::create_directory(partial, ec);
  if (ec) return errorAt(folder.string(), "cannot create the folder: " + ec.message());
  return std::unique_ptr<FrameSink>(new PngFolder(folder, partial));
}

}  // namespace avatara::render
