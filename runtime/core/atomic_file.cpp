#include "runtime/core/atomic_file.h"

#include "runtime/core/mounted_files.h"

#include <cerrno>
#include <cstring>
#include <random>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace avatara {

namespace fs = std::filesystem;

namespace {

std::string reason(int error) { return std::strerror(error); }

// A name beside the target that no other writer picks (same folder, so the rename is atomic),
// hidden, and ending in the target's extension for writers that choose a format by it.
fs::path temporaryBeside(const fs::path& target) {
  static thread_local std::mt19937_64 random{std::random_device{}()};
  char tag[32];
  std::snprintf(tag, sizeof tag, ".partial-%012llx", static_cast<unsigned long long>(random() & 0xffffffffffffULL));
  return target.parent_path() / ("." + target.stem().string() + tag + target.extension().string());
}

}  // namespace

Result<AtomicFile> AtomicFile::open(const fs::path& requested) {
  if (requested.empty() || !requested.has_filename()) return errorAt(requested.string(), "is not a file name");
  if (isUnderMount(requested))
    return errorAt(requested.string(), "is inside a package, which is read-only: unpack it (avatara unpack) to edit the avatar");
  std::error_code ec;
  fs::path target = requested;
  if (fs::is_symlink(fs::symlink_status(requested, ec))) {
    const fs::path resolved = fs::weakly_canonical(requested, ec);
    if (ec || resolved.empty()) return errorAt(requested.string(), "is a symbolic link that cannot be followed");
    target = resolved;
  }
  const fs::file_status status = fs::status(target, ec);
  mode_t mode = 0666;
  if (fs::exists(status)) {
    if (!fs::is_regular_file(status)) return errorAt(requested.string(), "exists and is not a regular file; not replaced");
    struct stat info {};
    if (::stat(target.c_str(), &info) == 0) mode = info.st_mode & 07777;
  }
  AtomicFile file;
  file.target_ = target;
  for (int attempt = 0; attempt < 8 && file.fd_ < 0; ++attempt) {
    file.temporary_ = temporaryBeside(target);
    file.fd_ = ::open(file.temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
    if (file.fd_ < 0 && errno != EEXIST) return errorAt(requested.string(), "cannot write: " + reason(errno));
  }
  if (file.fd_ < 0) return errorAt(requested.string(), "cannot create a temporary file beside it");
  // The umask applied at creation; an existing file's own permissions are kept exactly.
  if (fs::exists(status)) (void)::fchmod(file.fd_, mode);
  return file;
}

Result<AtomicFile> AtomicFile::reserve(const fs::path& target) {
  AVATARA_TRY(file, open(target));
  ::close(file.fd_);
  file.fd_ = -1;
  return file;
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : target_(std::move(other.target_)), temporary_(std::move(other.temporary_)), fd_(other.fd_), failed_(other.failed_) {
  other.fd_ = -1;
  other.temporary_.clear();
}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
  if (this != &other) {
    discard();
    target_ = std::move(other.target_);
    temporary_ = std::move(other.temporary_);
    fd_ = other.fd_;
    failed_ = other.failed_;
    other.fd_ = -1;
    other.temporary_.clear();
  }
  return *this;
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
}

Status AtomicFile::write(std::string_view bytes) {
  if (fd_ < 0 || failed_) return errorAt(target_.string(), "cannot write: the file is closed after an earlier error");
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      failed_ = true;
      const int error = n < 0 ? errno : ENOSPC;  // a write of nothing means no room
      return errorAt(target_.string(), "cannot write: " + reason(error));
    }
    p += n;
    left -= std::size_t(n);
  }
  return success();
}

Status AtomicFile::commit() {
  if (fd_ < 0 && !failed_ && !temporary_.empty()) fd_ = ::open(temporary_.c_str(), O_RDONLY | O_CLOEXEC);  // reserved
  if (fd_ < 0 || failed_) {
    discard();
    return errorAt(target_.string(), "not written: an earlier write failed");
  }
  // fsync before rename: otherwise a crash can leave the new name pointing at empty blocks.
  if (::fsync(fd_) != 0) {
    const int error = errno;
    discard();
    return errorAt(target_.string(), "cannot write: " + reason(error));
  }
  const int closed = ::close(fd_);
  fd_ = -1;
  if (closed != 0) {
    const int error = errno;
    discard();
    return errorAt(target_.string(), "cannot write: " + reason(error));
  }
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
    const int error = errno;
    discard();
    return errorAt(target_.string(), "cannot replace: " + reason(error));
  }
  temporary_.clear();
  return success();
}

Status writeFileAtomically(const fs::path& target, std::string_view bytes) {
  AVATARA_TRY(file, AtomicFile::open(target));
  AVATARA_CHECK(file.write(bytes));
  return file.commit();
}

}  // namespace avatara
