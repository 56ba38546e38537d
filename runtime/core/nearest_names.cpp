#include "runtime/core/nearest_names.h"

#include <algorithm>

#include "runtime/core/text.h"

namespace avatara {

namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::vector<std::string> nearestNames(const std::string& name, const std::vector<std::string>& known, std::size_t most) {
  const std::string wanted = toLower(name);
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const std::string& k : known) {
    const std::string candidate = toLower(k);
    std::size_t shared = 0;
    while (shared < wanted.size() && shared < candidate.size() && wanted[shared] == candidate[shared]) ++shared;
    const std::size_t distance = editDistance(wanted, candidate);
    const bool near = distance <= std::max<std::size_t>(2, wanted.size() / 3) || shared >= std::min<std::size_t>(4, wanted.size()) ||
                      candidate.find(wanted) != std::string::npos;
    if (near && !wanted.empty()) scored.emplace_back(shared >= 4 ? distance / 2 : distance, k);
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (const auto& [score, k] : scored)
    if (out.size() < most) out.push_back(k);
  return out;
}

std::string didYouMean(const std::string& name, const std::vector<std::string>& known) {
  const auto near = nearestNames(name, known);
  if (near.empty()) return {};
  std::string out = " (did you mean ";
  for (std::size_t i = 0; i < near.size(); ++i) out += (i ? ", " : "") + near[i];
  return out + "?)";
}

}  // namespace avatara
