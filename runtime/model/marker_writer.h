// Keeping fitted skeleton markers in the avatar description: the <marker>s of its <skeleton>
// replaced, the file otherwise exactly as its author wrote it (text spliced, not re-serialised,
// so layout and comments stay), written atomically.
#pragma once

#include <filesystem>

#include "runtime/body/marker_fit.h"
#include "runtime/core/result.h"

namespace avatara::model {

Status writeSkeletonMarkers(const std::filesystem::path& description, const body::Markers& markers);

// The markers of a description's <skeleton>, as written; empty when it has none or cannot be read.
body::Markers readSkeletonMarkers(const std::filesystem::path& description);

}  // namespace avatara::model
