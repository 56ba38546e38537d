// The sizes, counts and ranges Avatara accepts from users, in one place (docs/limits.md says
// why each is what it is). A value outside them is refused with a message naming it, so that a
// hostile or mistaken file ends in one line of error instead of a crash, a hang or an
// allocation the machine cannot make.
#pragma once

#include <cstddef>

namespace avatara::limits {

inline constexpr std::size_t kMiB = std::size_t(1) << 20;

// File sizes by kind. The largest real files are far below: the sample avatar's description
// is 3 KB, its muscle layout 14 KB, a CMU capture 1–6 MB.
inline constexpr std::size_t kMaxDescriptionBytes = 64 * kMiB;  // avatar files, layouts, knowledge bases, rules, configs
inline constexpr std::size_t kMaxScriptBytes = 16 * kMiB;       // a script or BML: about three million words
inline constexpr std::size_t kMaxTextBytes = 16 * kMiB;         // plain text to read or say
inline constexpr std::size_t kMaxMotionBytes = 512 * kMiB;      // a BVH or an authored clip
inline constexpr std::size_t kMaxTextureBytes = 64 * kMiB;     // an image a material names or a mesh file embeds
inline constexpr std::size_t kMaxMeshBytes = 1024 * kMiB;       // an Avatara mesh file (.amesh), textures embedded
inline constexpr std::size_t kMaxPackageBytes = 4096 * kMiB;    // an .avatara package, every entry in it

// XML nesting: our formats nest at most five deep; 128 leaves room for any honest file and
// keeps every reader's recursion far from the stack's end.
inline constexpr int kMaxXmlDepth = 128;

// Any number in an authored XML file (positions, radii, angles, times, weights): no honest
// quantity in metres, degrees or seconds comes near; beyond it, squares overflow floats.
inline constexpr double kMaxAuthoredMagnitude = 1e6;

// Speech: one sentence is one breath group for the TTS and the schedule; longer ones are cut
// into sentences by their author. A script may have many.
inline constexpr std::size_t kMaxWordsPerSentence = 2000;
inline constexpr std::size_t kMaxSentences = 100000;
// Behaviours and speeches in a BML file, all blocks together: the timing solver joins them as
// one problem per block (a block from a behaviour planner holds tens).
inline constexpr std::size_t kMaxBmlBehaviours = 2000;
inline constexpr double kMaxPauseSeconds = 60.0;

// Times anywhere in a performance or a motion (a clip's length, a request's time, a
// duration): a day of motion at 120 frames a second is 10 M frames per joint, already more
// than a request should allocate; an hour keeps every figure meaningful.
inline constexpr double kMaxPerformanceSeconds = 3600.0;
// Frame rates of captured and rendered motion.
inline constexpr double kMinFramesPerSecond = 1.0, kMaxFramesPerSecond = 1000.0;

// Intensities of expressions, visemes, action units and gestures: 1 is the full, authored
// strength; up to 2 for caricature.
inline constexpr double kMaxIntensity = 2.0;

// A pipeline's stages each run a thread.
inline constexpr std::size_t kMaxPipelineStages = 64;

}  // namespace avatara::limits
