// Writes muscle layouts (docs/muscle-layout.md), for the editor and for any tool that changes
// one. Round-trips: loading what was saved gives the same layout, number for number. Saving
// over an existing file keeps its text wherever the layout did not change — comments,
// alignment, the order of elements — and rewrites only the elements that did, so that saving
// an unchanged layout leaves the file byte for byte as it was.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "runtime/core/result.h"
#include "runtime/face/muscle_layout.h"

namespace avatara::face {

// The layout as a new file. Only what the file holds is written: a layout that went through
// mirrorPartners would write the derived partners too, so save the one that was loaded.
std::string formatMuscleLayout(const MuscleLayout& layout);

// `original` (the text `before` was read from) changed to hold `after`: unchanged elements
// keep their text, changed ones are rewritten in place, removed ones cut with their lines,
// new ones added after their kind's last element.
std::string mergeMuscleLayout(std::string_view original, const MuscleLayout& before, const MuscleLayout& after);

// Writes atomically. If `file` exists and reads as a layout it is merged into; otherwise (a new
// file, or one that no longer reads) the layout is written whole.
Status saveMuscleLayout(const MuscleLayout& layout, const std::filesystem::path& file);

}  // namespace avatara::face
