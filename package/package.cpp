#include "package/package.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <map>
#include <set>

#include <pugixml.hpp>
#include <xxhash.h>

#include "motiondb/database.h"
#include "motiondb/sqlite.h"
#include "runtime/core/atomic_file.h"
#include "runtime/core/build_config.h"
#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"
#include "runtime/core/mounted_files.h"
#include "runtime/core/xml_file.h"
#include "runtime/core/xml_text.h"
#include "runtime/io/mesh_importer.h"
#include "runtime/io/native_scene.h"
#include "runtime/model/avatar_description.h"
#include "runtime/model/description_files.h"

namespace avatara::package {

namespace fs = std::filesystem;
using motiondb::Connection;
using motiondb::Statement;

namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE package(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE contents(hash TEXT PRIMARY KEY, bytes INTEGER NOT NULL, data BLOB NOT NULL);
CREATE TABLE entries(path TEXT PRIMARY KEY, kind TEXT NOT NULL, hash TEXT NOT NULL REFERENCES contents(hash));
)sql";

// The file begins as every SQLite database does.
bool hasSqliteHeader(const fs::path& file) {
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) return false;
  char header[16] = {};
  const std::size_t read = std::fread(header, 1, sizeof header, f);
  std::fclose(f);
  return read == sizeof header && std::string_view(header, sizeof header) == std::string_view("SQLite format 3\0", 16);
}

std::string contentHash(std::string_view bytes) {
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  char text[33];
  std::snprintf(text, sizeof text, "%016llx%016llx", (unsigned long long)h.high64, (unsigned long long)h.low64);
  return text;
}

// What the element of a file attribute holds.
std::string kindOf(const model::FileAttribute& a) {
  const std::string element = a.element, attribute = a.attribute;
  if (element == "mesh") return "mesh";
  if (element == "material") return "texture";
  if (element == "face") return "face";
  if (element == "skeleton") return attribute == "template" ? "skeleton" : "joint-maps";
  return element;  // phonemes, behaviour-rules, reading
}

// An entry's name is safe: relative, '/'-separated, with no '.', '..' or empty part.
bool safeEntry(const std::string& path) {
  if (path.empty() || path.front() == '/' || path.find('\\') != std::string::npos || path.find('\0') != std::string::npos) return false;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string part = path.substr(start, end - start);
    if (part.empty() || part == "." || part == "..") return false;
    start = end + 1;
  }
  return true;
}

std::string nowUtc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

struct PlannedEntry {
  std::string path, kind, bytes;
};

// The entries of a description: each file it names, and the description naming them anew.
class Planner {
 public:
  Planner(const fs::path& description, const io::MeshImporter& importer, const DataSearchPath& searchPath)
      : description_(description), importer_(importer), searchPath_(searchPath) {}

  Result<std::vector<PlannedEntry>> plan() {
    AVATARA_TRY(text, readFileBounded(description_, limits::kMaxDescriptionBytes, "an avatar description"));
    AVATARA_TRY(xml, XmlFile::parse(text, description_));
    avatarName_ = xml.root().attribute("name").value();
    std::error_code ec;
    folder_ = fs::weakly_canonical(fs::absolute(description_), ec).parent_path();
    taken_.insert(kDescriptionEntry);
    std::vector<xml_text::Edit> edits;
    AVATARA_CHECK(planMeshes(xml));
    for (const model::FileAttribute& a : model::kFileAttributes) {
      for (const pugi::xpath_node& found : xml.root().select_nodes((std::string("//") + a.element).c_str())) {
        const pugi::xml_node node = found.node();
        const pugi::xml_attribute attribute = node.attribute(a.attribute);
        if (!attribute) continue;
        auto resolved = searchPath_.resolve(attribute.value(), description_);
        if (!resolved) return xml.error(node, std::string("attribute '") + a.attribute + "': " + resolved.error().message);
        const std::string file = fs::weakly_canonical(*resolved, ec).string();
        std::string entry;
        if (std::string(a.element) == "mesh") {
          entry = meshEntries_.at(file);
        } else if (auto it = byFile_.find(file); it != byFile_.end()) {
          entry = it->second;
        } else {
          AVATARA_TRY(bytes, readFileBounded(*resolved, limits::kMaxMotionBytes, "a file the avatar names"));
          entry = entryFor(file, "shared");
          byFile_[file] = entry;
          entries_.push_back({entry, kindOf(a), std::move(bytes)});
        }
        // The description names the entry instead; one element may name several files.
        const std::size_t open = std::size_t(node.offset_debug()) - 1;
        const xml_text::Span tag = xml_text::startTagSpan(text, open);
        auto same = std::find_if(edits.begin(), edits.end(), [&](const xml_text::Edit& e) { return e.span == tag; });
        const std::string from = same != edits.end() ? same->text : text.substr(tag.begin, tag.end - tag.begin);
        std::string changed = xml_text::withAttribute(from, a.attribute, entry);
        if (changed.empty()) return xml.error(node, "the tag cannot be rewritten");
        if (same != edits.end()) same->text = std::move(changed);
        else edits.push_back({tag, std::move(changed)});
      }
    }
    entries_.insert(entries_.begin(), {kDescriptionEntry, "description", xml_text::applyEdits(text, std::move(edits))});
    return std::move(entries_);
  }
  const std::string& avatarName() const { return avatarName_; }

 private:
  // Each mesh file once, as Avatara's own mesh file with only the objects the description uses
  // (the sample's Collada file holds clothes and hair it does not).
  Status planMeshes(const XmlFile& xml) {
    std::map<std::string, std::pair<fs::path, std::set<std::string>>> objects;  // canonical file → (resolved, objects; "" the only one)
    std::error_code ec;
    for (const pugi::xpath_node& found : xml.root().select_nodes("//mesh")) {
      const pugi::xml_node node = found.node();
      if (!node.attribute("src")) continue;
      auto resolved = searchPath_.resolve(node.attribute("src").value(), description_);
      if (!resolved) return xml.error(node, "attribute 'src': " + resolved.error().message);
      auto& [path, names] = objects[fs::weakly_canonical(*resolved, ec).string()];
      path = *resolved;
      names.insert(node.attribute("object").value());
    }
    for (const auto& [file, use] : objects) {
      auto scene = io::isNativeScene(use.first) ? io::readNativeScene(use.first) : importer_.read(use.first);
      if (!scene) return errorAt(use.first.string(), scene.error().message);
      io::ImportedScene kept;
      std::set<std::string> materials;
      for (const io::ImportedMesh& m : scene->meshes) {
        const bool wanted = use.second.count(m.mesh.name) || (use.second.count("") && scene->meshes.size() == 1);
        if (!wanted) continue;
        kept.meshes.push_back(m);
        materials.insert(m.material);
      }
      for (const model::Material& m : scene->materials)
        if (materials.count(m.id)) kept.materials.push_back(m);
      AVATARA_TRY(bytes, io::encodeNativeScene(kept));
      const std::string entry = entryFor(fs::path(file).replace_extension(io::kNativeSceneExtension).string(), "meshes", true);
      meshEntries_[file] = entry;
      entries_.push_back({entry, "mesh", std::move(bytes)});
    }
    return success();
  }

  // A file inside the description's folder keeps its place; another goes under `shared` (or the
  // meshes under `meshes`) by its name, numbered if the name is taken.
  std::string entryFor(const std::string& file, const std::string& elsewhere, bool alwaysElsewhere = false) {
    const fs::path relative = fs::path(file).lexically_relative(folder_);
    std::string entry;
    if (!alwaysElsewhere && !relative.empty() && *relative.begin() != ".." && safeEntry(relative.generic_string()))
      entry = relative.generic_string();
    else
      entry = elsewhere + "/" + fs::path(file).filename().string();
    const std::string stem = fs::path(entry).replace_extension().generic_string(), extension = fs::path(entry).extension().string();
    for (int n = 2; taken_.count(entry) || !safeEntry(entry); ++n) entry = stem + "-" + std::to_string(n) + extension;
    taken_.insert(entry);
    return entry;
  }

  fs::path description_, folder_;
  std::string avatarName_;
  const io::MeshImporter& importer_;
  const DataSearchPath& searchPath_;
  std::vector<PlannedEntry> entries_;
  std::map<std::string, std::string> byFile_, meshEntries_;
  std::set<std::string> taken_;
};

// The motion database as one self-contained SQLite image (its write-ahead log folded in).
Result<std::string> databaseImage(const fs::path& database, const fs::path& scratch) {
  AVATARA_TRY(opened, motiondb::Database::open(database));
  (void)opened;
  // Another package's database is an image already.
  if (auto packaged = readMountedFile(database)) return std::move(*packaged);
  AVATARA_TRY(connection, Connection::open(database, Connection::Mode::ReadOnly));
  std::error_code ec;
  fs::remove(scratch, ec);
  AVATARA_TRY(vacuum, connection.prepare("VACUUM INTO ?1"));
  vacuum.bind(1, scratch.string());
  if (auto done = vacuum.run(); !done) return errorAt(database.string(), "cannot be copied into the package: " + done.error().message);
  auto bytes = readFileBounded(scratch, limits::kMaxPackageBytes, "a motion database");
  fs::remove(scratch, ec);
  return bytes;
}

// Writes the entries and says what was written, as readPackageInfo would read it back.
Status writeEntries(const Connection& db, const std::vector<PlannedEntry>& entries, PackageInfo& info, const Progress& progress) {
  AVATARA_CHECK(db.execute(kSchema));
  AVATARA_CHECK(db.execute("PRAGMA application_id = " + std::to_string(kApplicationId)));
  AVATARA_CHECK(db.execute("PRAGMA user_version = " + std::to_string(kFormatVersion)));
  AVATARA_TRY(tx, motiondb::Transaction::begin(db));
  AVATARA_TRY(meta, db.prepare("INSERT INTO package(key, value) VALUES (?1, ?2)"));
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"format", std::to_string(kFormatVersion)}, {"avatar", info.avatarName}, {"description", kDescriptionEntry},
           {"created-by", info.createdBy}, {"created-at", info.createdAt}}) {
    meta.bind(1, key).bind(2, value);
    AVATARA_CHECK(meta.run());
    meta.reset();
  }
  AVATARA_TRY(content, db.prepare("INSERT OR IGNORE INTO contents(hash, bytes, data) VALUES (?1, ?2, ?3)"));
  AVATARA_TRY(entry, db.prepare("INSERT INTO entries(path, kind, hash) VALUES (?1, ?2, ?3)"));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const PlannedEntry& e = entries[i];
    const std::string hash = contentHash(e.bytes);
    content.bind(1, hash).bind(2, (long long)e.bytes.size())
        .bind(3, std::span<const std::byte>(reinterpret_cast<const std::byte*>(e.bytes.data()), e.bytes.size()));
    AVATARA_CHECK(content.run());
    content.reset();
    if (db.changes() > 0) info.contentBytes += e.bytes.size();  // a content new to the package
    entry.bind(1, e.path).bind(2, e.kind).bind(3, hash);
    AVATARA_CHECK(entry.run());
    entry.reset();
    info.entries.push_back({e.path, e.kind, hash, e.bytes.size()});
    if (progress) progress(i + 1, entries.size());
  }
  return tx.commit();
}

// A package read whole and checked.
struct Opened {
  PackageInfo info;
  std::map<std::string, std::string, std::less<>> files;
};

class PackageFiles final : public FileSource {
 public:
  explicit PackageFiles(std::map<std::string, std::string, std::less<>> files) : files_(std::move(files)) {}
  const std::string* find(std::string_view entry) const override {
    const auto it = files_.find(entry);
    return it == files_.end() ? nullptr : &it->second;
  }

 private:
  std::map<std::string, std::string, std::less<>> files_;
};

Result<Opened> openPackage(const fs::path& package) {
  const std::string name = package.string();
  std::error_code ec;
  if (!fs::exists(package, ec)) return errorAt(name, "does not exist");
  if (!fs::is_regular_file(package, ec)) return errorAt(name, "is not a file");
  AVATARA_TRY(db, Connection::open(package, Connection::Mode::ReadOnly));
  auto application = db.scalar("PRAGMA application_id");
  if (!application) {
    // An SQLite file whose header cannot be read whole is a damaged one, a truncated copy most often.
    if (hasSqliteHeader(package)) return errorAt(name, "is damaged, truncated perhaps: " + application.error().message);
    return errorAt(name, "is not an Avatara package (" + application.error().message + ")");
  }
  if (*application != kApplicationId) {
    char id[16];
    std::snprintf(id, sizeof id, "0x%08llx", (unsigned long long)(std::uint32_t)*application);
    return errorAt(name, std::string("is an SQLite file but not an Avatara package (application_id ") + id + ")");
  }
  AVATARA_TRY(version, db.scalar("PRAGMA user_version"));
  if (version > kFormatVersion)
    return errorAt(name, "is a package of format " + std::to_string(version) + ", written by a newer Avatara; this one reads up to " +
                             std::to_string(kFormatVersion));
  if (version < 1) return errorAt(name, "has no package format version (user_version 0): it was not finished");
  // A truncated or damaged file fails here, before any content is trusted.
  AVATARA_TRY(check, db.prepare("PRAGMA quick_check"));
  auto row = check.step();
  if (!row) return errorAt(name, "is damaged: " + row.error().message);
  if (*row && check.text(0) != "ok") return errorAt(name, "is damaged: " + check.text(0));

  Opened out;
  out.info.file = package;
  out.info.formatVersion = int(version);
  AVATARA_TRY(meta, db.prepare("SELECT key, value FROM package"));
  for (;;) {
    AVATARA_TRY(more, meta.step());
    if (!more) break;
    const std::string key = meta.text(0), value = meta.text(1);
    if (key == "avatar") out.info.avatarName = value;
    else if (key == "created-by") out.info.createdBy = value;
    else if (key == "created-at") out.info.createdAt = value;
  }
  AVATARA_TRY(list, db.prepare("SELECT e.path, e.kind, e.hash, c.bytes, c.data FROM entries e JOIN contents c ON c.hash = e.hash ORDER BY e.path"));
  std::set<std::string> counted;
  for (;;) {
    auto more = list.step();
    if (!more) return errorAt(name, "is damaged: " + more.error().message);
    if (!*more) break;
    Entry e{list.text(0), list.text(1), list.text(2), std::size_t(list.integer(3))};
    if (!safeEntry(e.path)) return errorAt(name, "entry '" + e.path + "' names a path outside the package; refused");
    const std::vector<std::byte> blob = list.blob(4);
    std::string bytes(reinterpret_cast<const char*>(blob.data()), blob.size());
    if (bytes.size() != e.bytes || contentHash(bytes) != e.hash)
      return errorAt(name, "entry '" + e.path + "' is damaged: its content does not match its hash");
    if (counted.insert(e.hash).second) out.info.contentBytes += e.bytes;
    out.files.emplace(e.path, std::move(bytes));
    out.info.entries.push_back(std::move(e));
  }
  const auto description = out.files.find(kDescriptionEntry);
  if (description == out.files.end()) return errorAt(name, std::string("has no ") + kDescriptionEntry + ": it holds no avatar");
  // The description may name only entries of the package: nothing on this machine is read for it.
  const fs::path describedAt = package / kDescriptionEntry;
  AVATARA_TRY(xml, XmlFile::parse(description->second, describedAt));
  for (const model::FileAttribute& a : model::kFileAttributes)
    for (const pugi::xpath_node& found : xml.root().select_nodes((std::string("//") + a.element).c_str())) {
      const pugi::xml_attribute attribute = found.node().attribute(a.attribute);
      if (!attribute) continue;
      const std::string value = attribute.value();
      if (!safeEntry(value))
        return xml.error(found.node(), std::string("attribute '") + a.attribute + "' names '" + value +
                                           "', outside the package; a package's description names only its entries");
      if (!out.files.count(value))
        return xml.error(found.node(), std::string("attribute '") + a.attribute + "' names '" + value + "', which the package does not hold");
    }
  return out;
}

}  // namespace

bool isPackageFile(const fs::path& file) { return file.extension() == kExtension || hasSqliteHeader(file); }

std::optional<fs::path> packagedMotionDatabase(const fs::path& package) {
  const fs::path database = package / kMotionDatabaseEntry;
  if (isPackageFile(package) && isFileOrEntry(database)) return database;
  return std::nullopt;
}

Result<PackageInfo> writePackage(const fs::path& description, const fs::path& out, const io::MeshImporter& importer,
                                 const DataSearchPath& searchPath, const PackOptions& options) {
  if (out.extension() != kExtension) return errorAt(out.string(), std::string("a package is written to a ") + kExtension + " file");
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_regular_file(out, ec)) return errorAt(out.string(), "exists and is not a regular file; not replaced");
  Planner planner(description, importer, searchPath);
  AVATARA_TRY(planned, planner.plan());
  if (options.motionDatabase) {
    AVATARA_TRY(image, databaseImage(*options.motionDatabase, fs::path(out).concat(".db-" + std::to_string(::getpid()))));
    planned.push_back({kMotionDatabaseEntry, "motion-db", std::move(image)});
  }
  // SQLite fills a temporary beside the target (the same file system, so the rename is
  // atomic); it is flushed and renamed only when whole. A killed export leaves no package.
  PackageInfo info{.file = out, .formatVersion = kFormatVersion, .avatarName = planner.avatarName(),
                   .createdBy = std::string("Avatara ") + kVersion, .createdAt = nowUtc(), .entries = {}, .contentBytes = 0};
  AVATARA_TRY(file, AtomicFile::reserve(out));
  {
    auto db = Connection::open(file.temporary(), Connection::Mode::ReadWriteCreate);
    if (!db) return errorAt(out.string(), "cannot be written: " + db.error().message);
    if (auto written = writeEntries(*db, planned, info, options.progress); !written)
      return errorAt(out.string(), "cannot be written: " + written.error().message);
  }
  AVATARA_CHECK(file.commit());
  // Listed as a reader lists them.
  std::sort(info.entries.begin(), info.entries.end(), [](const Entry& a, const Entry& b) { return a.path < b.path; });
  return info;
}

Result<PackageInfo> readPackageInfo(const fs::path& package) {
  AVATARA_TRY(opened, openPackage(package));
  return opened.info;
}

Result<fs::path> mountPackage(const fs::path& package) {
  AVATARA_TRY(opened, openPackage(package));
  std::error_code ec;
  const fs::path root = fs::absolute(package, ec).lexically_normal();
  mountFiles(root, std::make_shared<PackageFiles>(std::move(opened.files)));
  return root / kDescriptionEntry;
}

Result<model::Avatar> loadAvatar(const fs::path& file, const io::MeshImporter& importer, const DataSearchPath& searchPath) {
  if (!isPackageFile(file)) return model::loadAvatar(file, importer, searchPath);
  AVATARA_TRY(description, mountPackage(file));
  return model::loadAvatar(description, importer, DataSearchPath(std::vector<fs::path>{}));
}

Result<std::vector<fs::path>> unpackPackage(const fs::path& package, const fs::path& folder) {
  AVATARA_TRY(opened, openPackage(package));
  std::error_code ec;
  if (fs::exists(folder, ec)) {
    if (!fs::is_directory(folder, ec)) return errorAt(folder.string(), "exists and is not a folder");
    if (!fs::is_empty(folder, ec)) return errorAt(folder.string(), "is not empty; unpack into a new or empty folder");
  }
  std::vector<fs::path> written;
  for (const Entry& e : opened.info.entries) {
    const fs::path file = folder / fs::path(e.path);
    fs::create_directories(file.parent_path(), ec);
    if (ec) return errorAt(file.parent_path().string(), "cannot be made: " + ec.message());
    AVATARA_CHECK(writeFileAtomically(file, opened.files.at(e.path)));
    written.push_back(file);
  }
  return written;
}

}  // namespace avatara::package
