// The runtime's door out: an exporter writes what a command or the editor has — a posed
// avatar, a motion, a performance's schedule — to a file. Built in: Wavefront OBJ (a posed
// frame), BVH (a clip), the control protocol (.xml) and schedule JSON (.json) of a performance;
// plugins add theirs (glTF, packages). Which exporter writes a file is chosen here, in one
// place, by its extension in any letter case.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/core/result.h"
#include "runtime/io/registry.h"
#include "runtime/fwd.h"

namespace avatara::io {

// What there is to export; an exporter says which parts it needs.
struct ExportSubject {
  const model::Avatar* avatar = nullptr;
  const model::AvatarFrame* frame = nullptr;  // the avatar posed
  const face::FaceModel* face = nullptr;      // its muscle face, loaded (for morph targets)
  const body::Skeleton* skeleton = nullptr;
  const body::Clip* clip = nullptr;  // on `skeleton`
  const pipeline::Schedule* schedule = nullptr;
  const player::BodyLanguage* bodyLanguage = nullptr;  // the schedule's gestures as spliced
  std::string language{};                              // of the performance, for the record
  int sampleRate = 0;                                  // of its audio
};

class Exporter {
 public:
  virtual ~Exporter() = default;
  virtual std::string name() const = 0;
  virtual bool handles(const std::string& extension) const = 0;  // lower case, with the dot
  // What the subject lacks for this exporter ("a posed avatar"), or nothing.
  virtual std::optional<std::string> missing(const ExportSubject& subject) const = 0;
  // Writes the file atomically.
  virtual Status write(const ExportSubject& subject, const std::filesystem::path& file) const = 0;
};

class Exporters : public Registry<Exporter> {
 public:
  Exporters();  // the built-in ones
  // Chooses by extension and writes; an unknown extension or a subject lacking what the
  // exporter needs is an error naming the file.
  Status write(const ExportSubject& subject, const std::filesystem::path& file) const;
};

// The schedule JSON alone, for printing (`avatara say --json`).
std::string scheduleJson(const ExportSubject& subject);

}  // namespace avatara::io
