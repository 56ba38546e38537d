#include "runtime/speech/script_decoder.h"

#include <algorithm>
#include <limits>


namespace avatara::speech {

std::vector<ScriptedViseme> scriptOf(const std::vector<std::vector<int>>& words) {
  std::vector<ScriptedViseme> script{{kNeutralViseme, true}};
  for (const auto& word : words) {
    bool any = false;
    for (int v : word) {
      if (v < 1 || v > int(kVisemeClasses)) continue;
      if (any && script.back().viseme == v) continue;  // one mouth shape, held
      script.push_back({v, false});
      any = true;
    }
    if (any) script.push_back({kNeutralViseme, true});
  }
  return script;
}

namespace {
constexpr float kNone = -std::numeric_limits<float>::infinity();
}  // namespace

ScriptDecoder::ScriptDecoder(std::vector<ScriptedViseme> script, std::size_t lag, std::size_t minimum)
    : script_(std::move(script)), lag_(lag), m_(std::max<std::size_t>(1, minimum)) {
  if (script_.empty()) script_.push_back({kNeutralViseme, false});
  score_.assign(script_.size() * m_, kNone);
  next_.assign(script_.size() * m_, kNone);
}

// States: (place in the script, frames into it, capped at the minimum). A place is entered from
// the one before it once that has lasted its minimum, or from the one before that over an
// optional rest; the last state of a place holds it.
void ScriptDecoder::push(const VisemeLogProbabilities& logp, std::vector<int>& decided) {
  const std::size_t places = script_.size(), m = m_;
  const auto emit = [&](std::size_t p) { return logp[std::size_t(script_[p].viseme - 1)]; };
  if (frames_ == 0) {
    // The first frame is the first place, or the one after it when the first may be skipped.
    score_[0] = emit(0);
    if (places > 1 && script_[0].optional) score_[m] = emit(1);
  } else {
    std::vector<std::uint32_t> back(places * m, 0);
    for (std::size_t p = 0; p < places; ++p) {
      const float e = emit(p);
      // Into its first frame.
      float best = kNone;
      std::uint32_t from = 0;
      if (p >= 1 && score_[(p - 1) * m + m - 1] > best) best = score_[(p - 1) * m + m - 1], from = std::uint32_t((p - 1) * m + m - 1);
      if (p >= 2 && script_[p - 1].optional && score_[(p - 2) * m + m - 1] > best)
        best = score_[(p - 2) * m + m - 1], from = std::uint32_t((p - 2) * m + m - 1);
      next_[p * m] = best + e;
      back[p * m] = from;
      for (std::size_t d = 1; d < m; ++d) {
        float s = score_[p * m + d - 1];
        std::uint32_t origin = std::uint32_t(p * m + d - 1);
        if (d == m - 1 && score_[p * m + m - 1] > s) s = score_[p * m + m - 1], origin = std::uint32_t(p * m + m - 1);  // holding on
        next_[p * m + d] = s + e;
        back[p * m + d] = origin;
      }
      if (m == 1 && score_[p] + e > next_[p]) next_[p] = score_[p] + e, back[p] = std::uint32_t(p);
    }
    score_.swap(next_);
    back_.push_back(std::move(back));
  }
  ++frames_;
  if (lag_ != kWholeRecording && frames_ > lag_) {
    trace(frames_ - lag_, false, decided);
    while (back_.size() > lag_) back_.pop_front();
  }
}

void ScriptDecoder::finish(std::vector<int>& decided) {
  trace(frames_, true, decided);
  back_.clear();
}

// Decides frames [decided_, to) from the best state now, traced back. At the end the path must
// have reached the script's last place (or the one before an optional last rest) if it can.
void ScriptDecoder::trace(std::size_t to, bool final, std::vector<int>& decided) {
  if (to <= decided_ || frames_ == 0) return;
  std::size_t state = std::size_t(std::max_element(score_.begin(), score_.end()) - score_.begin());
  if (final) {
    const std::size_t places = script_.size(), m = m_;
    float best = kNone;
    for (std::size_t p = places - 1; p + 1 > 0; --p) {
      for (std::size_t d = 0; d < m; ++d)
        if (score_[p * m + d] > best) best = score_[p * m + d], state = p * m + d;
      if (!script_[p].optional) break;
    }
  }
  const std::size_t base = frames_ - back_.size();  // the frame of back_.front()
  std::vector<int> path(to - decided_);
  for (std::size_t k = frames_ - 1;; --k) {
    if (k < to) path[k - decided_] = script_[state / m_].viseme;
    if (k == decided_) break;
    state = back_[k - base][state];
  }
  decided.insert(decided.end(), path.begin(), path.end());
  decided_ = to;
}

}  // namespace avatara::speech
