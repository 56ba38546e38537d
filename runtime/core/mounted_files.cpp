#include "runtime/core/mounted_files.h"

#include <map>
#include <mutex>

namespace avatara {

namespace fs = std::filesystem;

namespace {

struct Mounts {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const FileSource>> byRoot;  // absolute, normal, generic form
};

Mounts& mounts() {
  static Mounts m;
  return m;
}

std::string key(const fs::path& path) {
  std::error_code ec;
  return fs::absolute(path, ec).lexically_normal().generic_string();
}

// Calls `use` with the entry's bytes (or null) under the lock; false if `path` is under no mount.
template <class Use>
bool withEntry(const fs::path& path, Use use) {
  Mounts& m = mounts();
  std::lock_guard lock(m.mutex);
  if (m.byRoot.empty()) return false;
  const std::string name = key(path);
  // The mount whose root is the longest prefix of the name, at a '/' (there are few mounts).
  const std::pair<const std::string, std::shared_ptr<const FileSource>>* best = nullptr;
  for (const auto& entry : m.byRoot) {
    const std::string& root = entry.first;
    if (name.size() > root.size() + 1 && name.compare(0, root.size(), root) == 0 && name[root.size()] == '/' &&
        (!best || root.size() > best->first.size()))
      best = &entry;
  }
  if (!best) return false;
  use(best->second->find(std::string_view(name).substr(best->first.size() + 1)));
  return true;
}

}  // namespace

void mountFiles(const fs::path& root, std::shared_ptr<const FileSource> source) {
  Mounts& m = mounts();
  std::lock_guard lock(m.mutex);
  m.byRoot[key(root)] = std::move(source);
}

std::optional<std::string> readMountedFile(const fs::path& path, bool* underMount) {
  std::optional<std::string> bytes;
  const bool under = withEntry(path, [&](const std::string* entry) {
    if (entry) bytes = *entry;
  });
  if (underMount) *underMount = under;
  return bytes;
}

bool isUnderMount(const fs::path& path) {
  return withEntry(path, [](const std::string*) {});
}

bool isFileOrEntry(const fs::path& path) {
  bool found = false;
  if (withEntry(path, [&](const std::string* entry) { found = entry != nullptr; })) return found;
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

}  // namespace avatara
