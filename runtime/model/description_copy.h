// "Save As" for an avatar description: the description written under another name, in any
// folder, still naming the same avatar. What the avatar owns — the files its references lead
// to inside the description's own folder (its face layout, knowledge bases, accessories) — is
// copied beside the new description at the same relative place; what it shares (phoneme maps,
// skeleton templates, meshes found on the data search path) stays where it is, the reference
// rewritten to find it from the new folder when it would not otherwise. The copy's text is the
// original's with only those attribute values changed.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/core/data_path.h"
#include "runtime/core/result.h"

namespace avatara::model {

struct DescriptionCopy {
  std::string text;  // the new description
  struct File {
    std::filesystem::path from, to;
  };
  std::vector<File> files;  // owned files to copy, by their absolute paths
};

// Plans the copy of `description` as `target` (no file is written). Fails, naming the element,
// where a reference does not resolve.
Result<DescriptionCopy> planDescriptionCopy(const std::filesystem::path& description, const std::filesystem::path& target,
                                            const DataSearchPath& searchPath);

// Carries the plan out: each owned file copied atomically (an existing file at the target is
// replaced), the description written last, so that a failure leaves no description naming
// files that are not there. The original is never touched; copying onto itself is refused.
// Gives the plan carried out.
Result<DescriptionCopy> copyDescription(const std::filesystem::path& description, const std::filesystem::path& target,
                       const DataSearchPath& searchPath);

}  // namespace avatara::model
