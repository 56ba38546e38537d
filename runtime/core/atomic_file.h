// Writing a file so that a reader, or a crash, sees the old contents or the new and never part
// of them: the bytes go to a temporary file beside the target, are flushed to disk, and the
// temporary is renamed over the target. Every writer of user files in Avatara goes through here.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>

#include "runtime/core/result.h"

namespace avatara {

// A file being written; nothing is visible at its path until commit() succeeds. Destroyed
// without a commit, it removes its temporary and leaves the target as it was.
class AtomicFile {
 public:
  // Refuses a target that exists and is not a regular file (a folder, a device, a pipe): those
  // are not ours to replace. A symbolic link is followed, and the file it names is replaced.
  static Result<AtomicFile> open(const std::filesystem::path& target);
  // For a writer that is not us (ffmpeg, SQLite): an empty temporary beside the target, with
  // the target's extension, for the writer to fill; commit() then flushes and renames it.
  static Result<AtomicFile> reserve(const std::filesystem::path& target);
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&& other) noexcept;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  // A short write or a full disk is an error naming the target; after one, commit() fails too.
  Status write(std::string_view bytes);
  Status write(const void* data, std::size_t size) { return write(std::string_view(static_cast<const char*>(data), size)); }
  // Flushes to disk and renames into place.
  Status commit();
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temporary_; }

 private:
  AtomicFile() = default;
  void discard();

  std::filesystem::path target_, temporary_;
  int fd_ = -1;
  bool failed_ = false;
};

// The whole file at once.
Status writeFileAtomically(const std::filesystem::path& target, std::string_view bytes);

}  // namespace avatara
