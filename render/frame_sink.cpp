#include "render/frame_sink.h"

#include <cstdio>

namespace avatara::render {

namespace {

class PngFolder final : public FrameSink {
 public:
  explicit PngFolder(std::filesystem::path folder) : folder_(std::move(folder)) {}

  Status write(const Image& frame) override {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", next_++);
    return writePng(frame, folder_ / name);  // each file atomically
  }
  Status finish() override { return success(); }

 private:
  std::filesystem::path folder_;
  std::size_t next_ = 0;
};

}  // namespace

Result<std::unique_ptr<FrameSink>> pngFolder(const std::filesystem::path& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return errorAt(folder.string(), "cannot create the folder: " + ec.message());
  return std::unique_ptr<FrameSink>(new PngFolder(folder));
}

}  // namespace avatara::render
