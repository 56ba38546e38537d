// Files that live inside another file — the entries of an `.avatara` package — read like any
// file by the name <package>/<entry> ("out/sample.avatara/face/muscles.xml"). A mounted source
// answers readFileBounded and the data search path for every name under its root, so the
// description reader, the face loader and the pipeline read a package with no change, and their
// messages name the package and the entry. No real file can be under a regular file, so a mount
// hides nothing. The runtime declares the source; the package library (SQLite) provides it.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace avatara {

class FileSource {
 public:
  virtual ~FileSource() = default;
  // The entry's bytes, or nothing if there is no such entry. Entries are relative, '/'-separated.
  virtual const std::string* find(std::string_view entry) const = 0;
};

// Mounts `source` at `root` (made absolute and lexically normal), replacing any source there.
// Mounts last for the process: what an avatar names is read whenever it is needed.
void mountFiles(const std::filesystem::path& root, std::shared_ptr<const FileSource> source);

// The bytes of `path` if it names an entry under a mount (a copy: a source may be replaced by a
// later mount of the same root); nothing if it is under no mount or names no entry there.
// `underMount` tells a missing entry (under a mount, so not to be looked for on disk) apart.
std::optional<std::string> readMountedFile(const std::filesystem::path& path, bool* underMount = nullptr);

// Whether `path` lies under a mount (an entry of it or not): nothing can be written there.
bool isUnderMount(const std::filesystem::path& path);

// A regular file on disk, or an entry of a mount.
bool isFileOrEntry(const std::filesystem::path& path);

}  // namespace avatara
