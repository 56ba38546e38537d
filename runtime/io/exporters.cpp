#include "runtime/io/exporter.h"

#include <cstdio>

#include "runtime/body/bvh.h"
#include "runtime/core/atomic_file.h"
#include "runtime/core/json_writer.h"
#include "runtime/io/registry.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/pipeline/control_protocol.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/player/body_language.h"

namespace avatara::io {

namespace {

// What a built-in exporter needs of the subject.
enum class Needs { PosedAvatar, Motion, Schedule };

// A built-in exporter: one extension, one kind of subject.
class BuiltIn : public Exporter {
 public:
  BuiltIn(std::string name, std::string extension, Needs needs) : name_(std::move(name)), extension_(std::move(extension)), needs_(needs) {}
  std::string name() const override { return name_; }
  bool handles(const std::string& extension) const override { return extension == extension_; }
  std::optional<std::string> missing(const ExportSubject& s) const override {
    switch (needs_) {
      case Needs::PosedAvatar: return s.avatar && s.frame ? std::nullopt : std::optional<std::string>("a posed avatar");
      case Needs::Motion: return s.skeleton && s.clip ? std::nullopt : std::optional<std::string>("a motion (a skeleton and a clip)");
      case Needs::Schedule: return s.schedule ? std::nullopt : std::optional<std::string>("a schedule");
    }
    return std::nullopt;
  }

 private:
  std::string name_, extension_;
  Needs needs_;
};

// Every mesh as an object ("o id"), in the avatar's order (body, eyes, then accessories),
// vertices in the mesh's own units and order, normals, triangles.
class ObjExporter final : public BuiltIn {
 public:
  ObjExporter() : BuiltIn("obj", ".obj", Needs::PosedAvatar) {}
  Status write(const ExportSubject& s, const std::filesystem::path& file) const override {
    std::string text = "# " + s.avatar->name + " (" + s.avatar->units + "), written by avatara\n";
    char line[128];
    std::size_t base = 1;
    for (const model::MeshFrame& mesh : s.frame->meshes) {
      text += "o " + mesh.instance->id + "\n";
      for (const auto& p : mesh.positions) {
        std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", double(p.x), double(p.y), double(p.z));
        text += line;
      }
      for (const auto& n : mesh.normals) {
        std::snprintf(line, sizeof line, "vn %.5f %.5f %.5f\n", double(n.x), double(n.y), double(n.z));
        text += line;
      }
      for (const auto& t : mesh.instance->mesh.triangles) {
        const std::size_t a = base + t[0], b = base + t[1], c = base + t[2];
        std::snprintf(line, sizeof line, "f %zu//%zu %zu//%zu %zu//%zu\n", a, a, b, b, c, c);
        text += line;
      }
      base += mesh.positions.size();
    }
    return writeFileAtomically(file, text);
  }
};

class BvhExporter final : public BuiltIn {
 public:
  BvhExporter() : BuiltIn("bvh", ".bvh", Needs::Motion) {}
  Status write(const ExportSubject& s, const std::filesystem::path& file) const override {
    return body::writeBvh(body::toBvh(*s.skeleton, *s.clip), file);
  }
};

class ControlProtocolExporter final : public BuiltIn {
 public:
  ControlProtocolExporter() : BuiltIn("control-protocol", ".xml", Needs::Schedule) {}
  Status write(const ExportSubject& s, const std::filesystem::path& file) const override {
    return pipeline::saveControlProtocol(*s.schedule, file);
  }
};

class ScheduleJsonExporter final : public BuiltIn {
 public:
  ScheduleJsonExporter() : BuiltIn("schedule-json", ".json", Needs::Schedule) {}
  Status write(const ExportSubject& s, const std::filesystem::path& file) const override {
    return writeFileAtomically(file, scheduleJson(s));
  }
};

}  // namespace

std::string scheduleJson(const ExportSubject& s) {
  const pipeline::Schedule& schedule = *s.schedule;
  const double lead = s.bodyLanguage ? s.bodyLanguage->lead : 0.0;
  JsonWriter json;
  json.beginObject();
  json.key("language").value(s.language);
  json.key("lead").value(lead);
  json.key("duration").value(schedule.duration);
  json.key("sampleRate").value(s.sampleRate);
  json.key("words").beginArray();
  for (const auto& w : schedule.words)
    json.beginObject().key("text").value(w.text).key("start").value(w.start).key("end").value(w.end).endObject();
  json.endArray();
  json.key("visemes").beginArray();
  for (const auto& v : schedule.visemes)
    json.beginObject().key("viseme").value(v.viseme).key("start").value(v.start).key("end").value(v.end).key("phonemes").value(v.phonemes).endObject();
  json.endArray();
  json.key("expressions").beginArray();
  for (const auto& e : schedule.expressions)
    json.beginObject().key("name").value(e.name).key("intensity").value(e.intensity).key("approach").value(e.approach)
        .key("peak").value(e.peak).key("relax").value(e.relax).key("end").value(e.end).endObject();
  json.endArray();
  json.key("head").beginArray();
  for (const auto& h : schedule.head)
    json.beginObject().key("action").value(h.kind).key("start").value(h.start).key("end").value(h.end).endObject();
  json.endArray();
  json.key("gaze").beginArray();
  for (const auto& g : schedule.gaze)
    json.beginObject().key("target").value(g.kind).key("start").value(g.start).key("end").value(g.end).endObject();
  json.endArray();
  // Gestures as spliced when a motion database realised them (times on the speech's clock),
  // as scheduled otherwise.
  json.key("gestures").beginArray();
  if (s.bodyLanguage)
    for (const auto& u : s.bodyLanguage->splice.units)
      json.beginObject().key("function").value(u.function).key("unit").value(u.unit).key("start").value(u.start - lead)
          .key("stroke").value(u.stroke - lead).key("requested").value(u.requested - lead).key("end").value(u.end - lead).endObject();
  else
    for (const auto& g : schedule.gestures)
      json.beginObject().key("function").value(g.kind).key("stroke").value(g.stroke).key("intensity").value(g.intensity).endObject();
  json.endArray();
  json.endObject();
  return json.text();
}

Exporters::Exporters() {
  add(std::make_unique<ObjExporter>());
  add(std::make_unique<BvhExporter>());
  add(std::make_unique<ControlProtocolExporter>());
  add(std::make_unique<ScheduleJsonExporter>());
}

Status Exporters::write(const ExportSubject& subject, const std::filesystem::path& file) const {
  const Exporter* exporter = forFile(file);
  if (!exporter) return errorAt(file.string(), "no exporter writes '" + file.extension().string() + "' files (registered: " + names() + ")");
  if (auto lacking = exporter->missing(subject)) return errorAt(file.string(), "the " + exporter->name() + " exporter needs " + *lacking);
  return exporter->write(subject, file);
}

}  // namespace avatara::io
