#include "runtime/model/description_copy.h"

#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"

#include <algorithm>
#include <fstream>
#include <iterator>

#include <pugixml.hpp>

#include "runtime/core/atomic_file.h"
#include "runtime/core/xml_file.h"
#include "runtime/core/xml_text.h"
#include "runtime/model/description_files.h"

namespace avatara::model {

namespace fs = std::filesystem;

namespace {

// `path` inside `folder` (both canonical): its path relative to the folder, else empty.
fs::path inside(const fs::path& path, const fs::path& folder) {
  const fs::path relative = path.lexically_relative(folder);
  if (relative.empty() || *relative.begin() == "..") return {};
  return relative;
}

// How the new description names a shared file it cannot find by the old name: relative when
// the two share a folder below the root (the pair can move together), else absolute.
std::string nameFrom(const fs::path& folder, const fs::path& file) {
  auto f = folder.begin(), g = file.begin();
  int common = 0;
  while (f != folder.end() && g != file.end() && *f == *g) ++f, ++g, ++common;
  if (common <= 1) return file.generic_string();
  return file.lexically_relative(folder).generic_string();
}

}  // namespace

Result<DescriptionCopy> planDescriptionCopy(const fs::path& description, const fs::path& target,
                                            const DataSearchPath& searchPath) {
  AVATARA_TRY(text, readFileBounded(description, limits::kMaxDescriptionBytes, "an avatar description"));
  // Parsed from the same text the edits are spliced into, so node offsets index it.
  AVATARA_TRY(xml, XmlFile::parse(text, description));

  std::error_code error;
  const fs::path from = fs::weakly_canonical(description, error);
  const fs::path to = fs::weakly_canonical(fs::absolute(target), error);
  if (from == to) return errorAt(target.string(), "is the description itself: save it instead");
  const fs::path ownedFolder = from.parent_path(), newFolder = to.parent_path();

  DescriptionCopy copy;
  std::vector<xml_text::Edit> edits;
  for (const FileAttribute& entry : kFileAttributes) {
    for (const pugi::xpath_node& found : xml.root().select_nodes((std::string("//") + entry.element).c_str())) {
      const pugi::xml_node node = found.node();
      const pugi::xml_attribute attribute = node.attribute(entry.attribute);
      if (!attribute) continue;
      const std::string name = attribute.value();
      const std::size_t open = std::size_t(node.offset_debug()) - 1;
      auto resolved = searchPath.resolve(name, description);
      if (!resolved) return xml.error(node, std::string("attribute '") + entry.attribute + "': " + resolved.error().message);
      if (fs::path(name).is_absolute()) continue;
      const fs::path file = fs::weakly_canonical(*resolved, error);

      std::string newName = name;
      if (const fs::path owned = inside(file, ownedFolder); !owned.empty()) {
        // The avatar's own file: copied to the same place beside the new description.
        const fs::path destination = newFolder / owned;
        const bool listed = std::any_of(copy.files.begin(), copy.files.end(),
                                        [&](const DescriptionCopy::File& f) { return f.from == file; });
        if (!listed && destination != file) copy.files.push_back({file, destination});
        newName = owned.generic_string();
      } else {
        // Shared: kept as written when the new place finds the same file by it.
        auto again = searchPath.resolve(name, to);
        if (!again || fs::weakly_canonical(*again, error) != file) newName = nameFrom(newFolder, file);
      }
      if (newName == name) continue;
      const xml_text::Span tag = xml_text::startTagSpan(text, open);
      std::string changed = xml_text::withAttribute(std::string_view(text).substr(tag.begin, tag.end - tag.begin),
                                                    entry.attribute, newName);
      if (changed.empty()) return xml.error(node, "the tag cannot be rewritten");
      // One element may name several files: its edits are folded into one.
      auto same = std::find_if(edits.begin(), edits.end(), [&](const xml_text::Edit& e) { return e.span == tag; });
      if (same != edits.end()) {
        same->text = xml_text::withAttribute(same->text, entry.attribute, newName);
      } else {
        edits.push_back({tag, std::move(changed)});
      }
    }
  }
  copy.text = xml_text::applyEdits(text, std::move(edits));
  return copy;
}

Result<DescriptionCopy> copyDescription(const fs::path& description, const fs::path& target, const DataSearchPath& searchPath) {
  AVATARA_TRY(plan, planDescriptionCopy(description, target, searchPath));
  // Everything is checked before anything is written: a target that is a device or a folder
  // (--out /dev/full) must not leave the avatar's files scattered beside it.
  std::error_code error;
  const auto notOurs = [&](const fs::path& file) { return fs::exists(file, error) && !fs::is_regular_file(file, error); };
  if (notOurs(target)) return errorAt(target.string(), "exists and is not a regular file; not replaced");
  for (const DescriptionCopy::File& file : plan.files)
    if (notOurs(file.to)) return errorAt(file.to.string(), "exists and is not a regular file; not replaced");
  // What this copy makes, removed again if it fails half way.
  struct Made {
    std::vector<fs::path> folders, files;
    bool kept = false;
    ~Made() {
      if (kept) return;
      std::error_code ignored;
      for (auto f = files.rbegin(); f != files.rend(); ++f) fs::remove(*f, ignored);
      for (auto d = folders.rbegin(); d != folders.rend(); ++d) fs::remove(*d, ignored);  // only if empty
    }
  } made;
  const auto makeFolder = [&](const fs::path& folder) -> Status {
    std::vector<fs::path> missing;
    for (fs::path f = folder; !f.empty() && !fs::exists(f, error); f = f.parent_path()) missing.push_back(f);
    fs::create_directories(folder, error);
    if (error) return errorAt(folder.string(), "cannot be made: " + error.message());
    made.folders.insert(made.folders.end(), missing.rbegin(), missing.rend());
    return success();
  };
  const auto write = [&](const fs::path& file, std::string_view bytes) -> Status {
    const bool existed = fs::exists(file, error);
    AVATARA_CHECK(writeFileAtomically(file, bytes));
    if (!existed) made.files.push_back(file);
    return success();
  };
  for (const DescriptionCopy::File& file : plan.files) {
    AVATARA_TRY(bytes, readFileBounded(file.from, limits::kMaxMotionBytes, "a file the avatar names"));
    AVATARA_CHECK(makeFolder(file.to.parent_path()));
    AVATARA_CHECK(write(file.to, bytes));
  }
  AVATARA_CHECK(makeFolder(fs::absolute(target).parent_path()));
  AVATARA_CHECK(write(target, plan.text));
  made.kept = true;
  return plan;
}

}  // namespace avatara::model
