#include "apps/avatara/db_support.h"

#include <iostream>

#include <QJsonArray>
#include <QJsonDocument>

namespace avatara::cli::db {

void print(const QJsonObject& o) { std::cout << QJsonDocument(o).toJson(QJsonDocument::Indented).toStdString(); }

bool parseId(const std::string& text, long long& out) { return parseNumber(text, out) && out >= 0; }

std::optional<int> parse(const std::string& name, const std::vector<std::string>& args, std::vector<FlagSpec> specs,
                         const std::string& synopsis, const std::string& summary, Command& out) {
  specs.push_back({"json", "", "print the result as JSON"});
  const std::string command = "db " + name;
  if (auto exit = parseCommand(command, args, specs, {"avatara db " + name + " DB " + synopsis, summary}, out.flags, true)) return exit;
  if (out.flags.positional().empty()) return usageError(command, "the database file is required (avatara db " + name + " DB ...)");
  out.name = command;
  out.db = out.flags.positional().front();
  return std::nullopt;
}

std::optional<int> readSegmentation(const Command& c, motiondb::SegmentationOptions& options) {
  if (!numberFlag(c.flags, "min", 1e-3, 600.0, options.minSeconds)) return usageError(c.name, "--min must be seconds > 0");
  if (!numberFlag(c.flags, "max", options.minSeconds + 1e-3, 3600.0, options.maxSeconds))
    return usageError(c.name, "--max must be seconds > --min");
  return std::nullopt;
}

QJsonObject unitJson(const motiondb::UnitRow& u, float fps) {
  QJsonArray annotations;
  for (const auto& a : u.annotations)
    annotations.append(QJsonObject{{"id", a.id}, {"function", q(a.function)}, {"intensity", a.intensity},
                                   {"annotator", q(a.annotator)}, {"note", q(a.note)}, {"created", q(a.createdAt)}});
  QJsonObject phases;
  for (const auto& [name, frame] : u.phases) phases[q(name)] = double(frame - float(u.first)) / fps;
  QJsonArray estimated;  // sync points the database guessed and nobody has accepted yet
  for (const auto& name : u.estimated) estimated.append(q(name));
  return {{"id", u.id}, {"clip", u.clip}, {"clipName", q(u.clipName)}, {"kind", q(u.kind)}, {"first", qint64(u.first)},
          {"last", qint64(u.last)}, {"seconds", double(u.last - u.first) / fps}, {"annotations", annotations},
          {"phases", phases}, {"estimated", estimated}};
}

void printUnits(const std::vector<motiondb::UnitRow>& units, float fps) {
  for (const auto& u : units) {
    std::cout << "unit " << u.id << "  clip " << u.clip << " (" << u.clipName << ")  frames " << u.first << ".." << u.last
              << "  " << u.kind;
    for (const auto& a : u.annotations) std::cout << "  " << a.function << "@" << a.intensity;
    if (auto s = u.phases.find("stroke"); s != u.phases.end()) std::cout << "  stroke " << (s->second - float(u.first)) / fps << " s";
    std::cout << "\n";
  }
}

}  // namespace avatara::cli::db
