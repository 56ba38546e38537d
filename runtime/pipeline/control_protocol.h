// The XML control protocol (docs/control-protocol.md): a schedule's form between processes and
// on disk. Written by `avatara schedule` and `say --schedule`, read back by whoever plays it
// elsewhere; in one process the schedule stays typed (schedule.h).
#pragma once

#include <filesystem>

#include <pugixml.hpp>

#include "runtime/core/result.h"
#include "runtime/pipeline/schedule.h"

namespace avatara {
class XmlFile;
}

namespace avatara::pipeline {

inline constexpr int kControlProtocolVersion = 1;

// The whole schedule as a <control-protocol> document.
void writeControlProtocol(const Schedule& schedule, pugi::xml_document& into);
// Atomically, to a file.
Status saveControlProtocol(const Schedule& schedule, const std::filesystem::path& file);

// Reads and validates: an unknown version, a missing or non-finite time, an end before its start,
// a viseme id outside 1..20 or an intensity outside its range is an error naming the file, line
// and element. Unknown elements are skipped (a newer writer may add some within a version).
Result<Schedule> readControlProtocol(const XmlFile& file);
Result<Schedule> loadControlProtocol(const std::filesystem::path& file);

// One <viseme> element, as the lip-sync stages append them to an utterance and the protocol
// carries them; times shifted by `offset`.
void appendViseme(pugi::xml_node parent, const speech::VisemeSegment& segment, double offset = 0.0);

}  // namespace avatara::pipeline
