// Where data files named by relative paths are found: first the folder of the file that names
// them, then each folder of $AVATARA_DATA_PATH (colon-separated), then the system folders the
// build was configured with (Debian's install locations). Nothing is found relative to the
// binary, and no data path is written into code.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/core/result.h"

namespace avatara {

class DataSearchPath {
 public:
  // The environment's and the build's folders, in that order.
  static DataSearchPath fromEnvironment();

  explicit DataSearchPath(std::vector<std::filesystem::path> folders = {});

  // Resolves `name` (as written in `referrer`, a file) to an existing file. Absolute names are
  // taken as they are. The error lists every folder searched; the caller says where the name
  // was written.
  Result<std::filesystem::path> resolve(const std::string& name,
                                        const std::filesystem::path& referrer) const;

  const std::vector<std::filesystem::path>& folders() const { return folders_; }

 private:
  std::vector<std::filesystem::path> folders_;
};

// Splits "a:b::c" into {a, b, c}; empty entries are dropped.
std::vector<std::filesystem::path> splitSearchPath(const std::string& list);

}  // namespace avatara
