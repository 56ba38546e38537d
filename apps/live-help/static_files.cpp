#include "apps/live-help/static_files.h"

#include <algorithm>
#include <map>

namespace avatara::livehelp {

namespace {

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Percent-decoding, once; a malformed escape refuses the path.
std::optional<std::string> decoded(std::string_view path) {
  std::string out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] != '%') {
      out += path[i];
      continue;
    }
    if (i + 2 >= path.size()) return std::nullopt;
    const int hi = hexValue(path[i + 1]), lo = hexValue(path[i + 2]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out += char(hi * 16 + lo);
    i += 2;
  }
  return out;
}

bool inside(const std::filesystem::path& folder, const std::filesystem::path& file) {
  const auto [f, _] = std::mismatch(folder.begin(), folder.end(), file.begin(), file.end());
  return f == folder.end();
}

}  // namespace

std::optional<std::filesystem::path> resolveStatic(const std::vector<Mount>& mounts, std::string_view requestPath) {
  // The query and fragment are not part of the file's name.
  requestPath = requestPath.substr(0, requestPath.find_first_of("?#"));
  const auto path = decoded(requestPath);
  if (!path || path->empty() || path->front() != '/') return std::nullopt;
  // A decoded "%25" is a literal '%': decoding again would be double decoding, so a '%' left
  // over is refused rather than guessed at.
  if (path->find_first_of(std::string("\\%\0", 3)) != std::string::npos) return std::nullopt;
  std::size_t from = 1;
  while (from <= path->size()) {
    const std::size_t slash = std::min(path->find('/', from), path->size());
    const std::string_view segment(path->data() + from, slash - from);
    if (segment == "." || segment == "..") return std::nullopt;
    from = slash + 1;
  }
  // The longest prefix wins ("/vendor/three/" before "/").
  const Mount* mount = nullptr;
  for (const Mount& m : mounts)
    if (path->compare(0, m.prefix.size(), m.prefix) == 0 && (!mount || m.prefix.size() > mount->prefix.size())) mount = &m;
  if (!mount) return std::nullopt;
  std::string relative = path->substr(mount->prefix.size());
  if (relative.empty() || relative.back() == '/') relative += "index.html";
  std::error_code ec;
  const std::filesystem::path folder = std::filesystem::weakly_canonical(mount->folder, ec);
  if (ec) return std::nullopt;
  const std::filesystem::path file = std::filesystem::weakly_canonical(folder / relative, ec);
  if (ec || !inside(folder, file)) return std::nullopt;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  return file;
}

std::string contentType(const std::filesystem::path& file) {
  static const std::map<std::string, std::string> types{
      {".html", "text/html; charset=utf-8"}, {".js", "text/javascript; charset=utf-8"}, {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},   {".json", "application/json"},             {".glb", "model/gltf-binary"},
      {".png", "image/png"},                 {".svg", "image/svg+xml"},                 {".wav", "audio/wav"},
      {".wasm", "application/wasm"},         {".txt", "text/plain; charset=utf-8"}};
  const auto found = types.find(file.extension().string());
  return found == types.end() ? "application/octet-stream" : found->second;
}

}  // namespace avatara::livehelp
