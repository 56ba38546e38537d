// The timings of a sampled performance as TalkingHead (met4citizen/TalkingHead) and players like
// it take them for `speakAudio`: the words and the Oculus visemes with their start times and
// durations in milliseconds, on the animation's clock (the WAV beside it starts at 0 too).
#pragma once

#include <string>

#include "plugins/gltf/performance_animation.h"

namespace avatara::gltf {

// {"audio", "words", "wtimes", "wdurations", "visemes", "vtimes", "vdurations", "speechStart"}.
std::string talkingHeadJson(const SampledPerformance& sampled);

}  // namespace avatara::gltf
