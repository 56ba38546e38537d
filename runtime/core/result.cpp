#include "runtime/core/result.h"

namespace avatara {

Error errorAt(const std::string& file, int line, const std::string& what) {
  return Error{file + ":" + std::to_string(line) + ": " + what};
}

Error errorAt(const std::string& file, const std::string& what) {
  return Error{file + ": " + what};
}

}  // namespace avatara
