// ELAN exchange: a clip's annotations as an EAF 3.0 file, so gesture researchers can annotate
// in the tool they already know and hand the result back. Tiers: "unit" (the clip's units,
// valued by kind), "function" (a unit's communicative function, from a controlled vocabulary
// that is the database's taxonomy; a second annotation of a unit goes to "function-2" and so
// on), "phase" (preparation, pre-stroke-hold, stroke, post-stroke-hold, retraction), "sync"
// (the BML sync points, each a 1 ms interval, for ELAN has no point annotations), and where
// needed "annotator", "note" and "intensity" tiers aligned with the function tier. Times are
// integer milliseconds in integer time slots with unique ids.
//
// Reading is forgiving where ELAN is: time slots without a value (unaligned, as ELAN writes
// them inside a chain of annotations) are interpolated, symbolic-association child tiers
// (REF_ANNOTATION) take their parent's times, tier names match without case and with an
// "@annotator" or "-N" suffix, and the phase names gesture coders use ("prep", "hold",
// "retract") are understood. It is strict where a silent guess would be wrong: a function
// outside the taxonomy, a phase it cannot name, or a sync point outside every unit is an error
// naming the file and line, and nothing is written.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "motiondb/database.h"

namespace avatara::motiondb {

struct EafSummary {
  long long clip = 0;
  std::size_t units = 0, annotations = 0, syncPoints = 0;
  std::vector<std::string> warnings;  // tiers that were not understood and so skipped
};

// Writes `clip`'s annotations to `file` (atomically).
Result<EafSummary> exportEaf(const Database& db, long long clip, const std::filesystem::path& file);

// What `file` says `clip`'s units should be (no id: all new). Without `clip`, the file must
// name one of the database's clips (the header's avatara-content-hash property, as exportEaf
// writes it).
Result<ClipUnits> readEaf(const Database& db, const std::filesystem::path& file, std::optional<long long> clip,
                          EafSummary* summary = nullptr);

// readEaf, then the clip's units replaced by it in one transaction.
Result<EafSummary> importEaf(Database& db, const std::filesystem::path& file, std::optional<long long> clip = {});

}  // namespace avatara::motiondb
