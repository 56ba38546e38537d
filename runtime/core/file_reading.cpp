#include "runtime/core/file_reading.h"

#include "runtime/core/mounted_files.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace avatara {

std::string describeBytes(std::size_t bytes) {
  if (bytes >= (std::size_t(1) << 20) && bytes % (std::size_t(1) << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= 1024 && bytes % 1024 == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

Result<std::string> readFileBounded(const std::filesystem::path& path, std::size_t maxBytes, std::string_view kind) {
  const std::string name = path.string();
  const std::string tooLarge = "is larger than the " + describeBytes(maxBytes) + " Avatara accepts for " + std::string(kind) +
                               " (docs/limits.md)";
  // An entry of a package is read from the package.
  bool underMount = false;
  if (auto entry = readMountedFile(path, &underMount)) {
    if (entry->size() > maxBytes) return errorAt(name, tooLarge);
    return std::move(*entry);
  }
  if (underMount) return errorAt(name, "is not in the package");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    if (error == ENOENT) return errorAt(name, "does not exist");
    return errorAt(name, std::string("cannot open: ") + std::strerror(error));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0) return errorAt(name, std::string("cannot read: ") + std::strerror(errno));
  if (S_ISDIR(info.st_mode)) return errorAt(name, "is a folder, not " + std::string(kind));
  std::string text;
  if (S_ISREG(info.st_mode)) {
    if (std::size_t(info.st_size) > maxBytes) return errorAt(name, tooLarge);
    text.reserve(std::size_t(info.st_size));
  }
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errorAt(name, std::string("cannot read: ") + std::strerror(errno));
    if (n == 0) break;
    if (text.size() + std::size_t(n) > maxBytes) return errorAt(name, tooLarge);
    text.append(buffer, std::size_t(n));
  }
  return text;
}

}  // namespace avatara
