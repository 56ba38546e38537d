// What an .avatara package holds, for `info` and `export --json`.
#pragma once

#include <string>

#include "package/package.h"

namespace avatara::cli {

// {"file", "format", "avatar", "createdBy", "createdAt", "contentBytes", "entries": [{path, kind, bytes, hash}]}
// (with "seconds" when given).
std::string packageJson(const package::PackageInfo& info, double seconds = -1.0);
std::string packageText(const package::PackageInfo& info);

}  // namespace avatara::cli
