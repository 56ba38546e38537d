// Reading a user's file whole, bounded: a folder, a device that never ends (/dev/zero) or a
// file larger than its kind allows is an error naming the file and the limit, never an
// allocation that aborts or an exception from the stream library.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "runtime/core/result.h"

namespace avatara {

// `kind` names the file in the message ("a script", "a BVH file"). Pipes and character devices
// are read up to the limit (a script on standard input is fine); a folder is refused.
Result<std::string> readFileBounded(const std::filesystem::path& path, std::size_t maxBytes, std::string_view kind);

// "16 MiB", "512 KiB" for messages.
std::string describeBytes(std::size_t bytes);

}  // namespace avatara
