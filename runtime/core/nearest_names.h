// "Did you mean ...?" for a name that is not known: the known names a user most likely meant,
// by edit distance or a shared beginning (happy → happiness), best first.
#pragma once

#include <string>
#include <vector>

namespace avatara {

std::vector<std::string> nearestNames(const std::string& name, const std::vector<std::string>& known, std::size_t most = 3);

// " (did you mean happiness?)", " (did you mean joy, happiness?)" or "" when none is near.
std::string didYouMean(const std::string& name, const std::vector<std::string>& known);

}  // namespace avatara
