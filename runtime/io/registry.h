// A list of plugin objects (clip importers, exporters) asked in the order they were added, and
// chosen by the file they are to handle: its extension, in any letter case, in one place.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace avatara::io {

// ".BVH" → ".bvh".
std::string lowerExtension(const std::filesystem::path& file);

template <typename T>
class Registry {
 public:
  void add(std::unique_ptr<T> item) { items_.push_back(std::move(item)); }
  // The first whose handles(extension) is true.
  const T* forFile(const std::filesystem::path& file) const {
    const std::string extension = lowerExtension(file);
    for (const auto& item : items_)
      if (item->handles(extension)) return item.get();
    return nullptr;
  }
  const T* named(const std::string& name) const {
    for (const auto& item : items_)
      if (item->name() == name) return item.get();
    return nullptr;
  }
  // "bvh, assimp", for messages.
  std::string names() const {
    std::string out;
    for (const auto& item : items_) out += (out.empty() ? "" : ", ") + item->name();
    return out;
  }

 private:
  std::vector<std::unique_ptr<T>> items_;
};

}  // namespace avatara::io
