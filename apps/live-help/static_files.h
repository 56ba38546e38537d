// The page's files, served from folders on disk under URL prefixes, and nothing outside them:
// a request path is percent-decoded once and refused if any segment is "." or "..", holds a
// backslash or a NUL, or if the file it names resolves (symbolic links followed) outside its
// folder. Encoded tricks (%2e%2e, %2f, %5c, double encoding) decode to one of those and are
// refused the same way.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace avatara::livehelp {

struct Mount {
  std::string prefix;            // "/", "/vendor/three/"
  std::filesystem::path folder;  // what it serves
};

// The file a request path names, or nothing (refused or absent). "/" and a folder's path serve
// its index.html.
std::optional<std::filesystem::path> resolveStatic(const std::vector<Mount>& mounts, std::string_view requestPath);

// "text/html; charset=utf-8", "text/javascript", ... by extension.
std::string contentType(const std::filesystem::path& file);

}  // namespace avatara::livehelp
