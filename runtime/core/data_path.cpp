#include "runtime/core/data_path.h"

#include "runtime/core/mounted_files.h"

#include <cstdlib>
#include <system_error>

#include "runtime/core/build_config.h"

namespace avatara {

namespace fs = std::filesystem;

std::vector<fs::path> splitSearchPath(const std::string& list) {
  std::vector<fs::path> folders;
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t end = list.find(':', start);
    if (end == std::string::npos) end = list.size();
    if (end > start) folders.emplace_back(list.substr(start, end - start));
    start = end + 1;
  }
  return folders;
}

DataSearchPath DataSearchPath::fromEnvironment() {
  std::vector<fs::path> folders;
  if (const char* env = std::getenv("AVATARA_DATA_PATH")) folders = splitSearchPath(env);
  for (auto& folder : splitSearchPath(kSystemDataPath)) folders.push_back(std::move(folder));
  return DataSearchPath(std::move(folders));
}

DataSearchPath::DataSearchPath(std::vector<fs::path> folders) : folders_(std::move(folders)) {}

Result<fs::path> DataSearchPath::resolve(const std::string& name, const fs::path& referrer) const {
  std::error_code ec;
  const fs::path wanted(name);
  if (wanted.is_absolute()) {
    if (isFileOrEntry(wanted)) return wanted;
    return Error{"data file '" + name + "' does not exist"};
  }

  std::vector<fs::path> candidates;
  candidates.push_back(referrer.parent_path());
  candidates.insert(candidates.end(), folders_.begin(), folders_.end());
  std::string searched;
  for (const auto& folder : candidates) {
    const fs::path path = folder / wanted;
    if (isFileOrEntry(path)) return path;
    searched += (searched.empty() ? "" : ", ") + (folder.empty() ? std::string(".") : folder.string());
  }
  return Error{"data file '" + name + "' not found in " + searched + " (set AVATARA_DATA_PATH to add folders)"};
}

}  // namespace avatara
