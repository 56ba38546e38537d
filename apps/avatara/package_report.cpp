#include "apps/avatara/package_report.h"

#include <iomanip>
#include <sstream>

#include "runtime/core/json_writer.h"

namespace avatara::cli {

std::string packageJson(const package::PackageInfo& info, double seconds) {
  JsonWriter json;
  json.beginObject().key("file").value(info.file.string()).key("format").value(info.formatVersion);
  json.key("avatar").value(info.avatarName).key("createdBy").value(info.createdBy).key("createdAt").value(info.createdAt);
  json.key("contentBytes").value(info.contentBytes);
  if (seconds >= 0.0) json.key("seconds").value(seconds);
  json.key("entries").beginArray();
  for (const package::Entry& e : info.entries)
    json.beginObject().key("path").value(e.path).key("kind").value(e.kind).key("bytes").value(e.bytes).key("hash").value(e.hash).endObject();
  json.endArray().endObject();
  return json.text();
}

std::string packageText(const package::PackageInfo& info) {
  std::ostringstream out;
  out << "package " << info.file.string() << " (format " << info.formatVersion << ", " << info.createdBy << ", " << info.createdAt
      << "): " << info.entries.size() << " entries, " << std::fixed << std::setprecision(1) << double(info.contentBytes) / 1e6
      << " MB\n";
  for (const package::Entry& e : info.entries) out << "  " << e.path << "  " << e.kind << "  " << e.bytes << " bytes\n";
  return out.str();
}

}  // namespace avatara::cli
