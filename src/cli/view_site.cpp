#include "cli/view_site.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <utility>

#include "core/errors.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

namespace {

// Hidden names (.git, an editor's swap file) are never part of a built page.
bool is_hidden(const fs::path& p) {
  return p.filename().string().starts_with('.');
}

// Whether `inner` is `outer` or below it, component by component: both canonical, so a link's
// target is judged by where it really is.
bool is_within(const fs::path& inner, const fs::path& outer) {
  const auto [mismatch, unused] =
      std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return mismatch == outer.end();
}

// The path a request names `file` by: "/" and its path below the root, '/' between names.
std::string url_path(const fs::path& base, const fs::path& file) {
  std::string url = "/";
  url += file.lexically_relative(base).generic_string();
  return url;
}

std::string root_context(const fs::path& root) {
  return "--root " + root.string() + ": ";
}

std::string read_bytes(const fs::path& root, const fs::path& file, std::uintmax_t size) {
  std::string bytes(size, '\0');
  std::ifstream in(file, std::ios::binary);
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (!in || in.gcount() != static_cast<std::streamsize>(size))
    throw EnvironmentError(root_context(root) + "cannot read " + file.string());
  return bytes;
}

}  // namespace

Site Site::load(const fs::path& root) {
  const fs::path base = fs::canonical(root);
  Site site;
  std::uintmax_t total = 0;
  for (auto it = fs::recursive_directory_iterator(base); it != fs::recursive_directory_iterator();
       ++it) {
    const fs::directory_entry& entry = *it;
    if (is_hidden(entry.path())) {
      it.disable_recursion_pending();
      continue;
    }
    // Follows links: a link to a directory, a FIFO (whose read would block) or a socket is
    // skipped; the iterator does not descend through links to directories.
    if (!entry.is_regular_file()) continue;
    const fs::path target = fs::canonical(entry.path());
    if (!is_within(target, base)) {
      site.links_outside_.push_back(entry.path());
      continue;
    }
    if (site.files_.size() == kMaxSiteFiles)
      throw InputError(root_context(root) + "more than " + std::to_string(kMaxSiteFiles) +
                       " files; the viewer holds its page in memory: name the directory of the "
                       "built page");
    const std::uintmax_t size = fs::file_size(target);
    total += size;
    if (total > kMaxSiteBytes)
      throw InputError(root_context(root) + "its files pass " +
                       std::to_string(kMaxSiteBytes >> 20) + " MiB in all at " +
                       entry.path().string() + " (" + std::to_string(size) +
                       " bytes); the viewer holds its page in memory: name the directory of the "
                       "built page");
    site.files_.emplace(url_path(base, entry.path()),
                        SiteFile{read_bytes(root, target, size), mime_type(entry.path())});
  }
  return site;
}

const SiteFile* Site::find(std::string_view path) const {
  std::string key(path);
  if (key.ends_with('/')) key += "index.html";
  const auto it = files_.find(key);
  return it == files_.end() ? nullptr : &it->second;
}

std::string mime_type(const fs::path& name) {
  // The types a browser needs right to run the page: a script served as anything else is
  // refused, and WebAssembly compiles streaming only as application/wasm.
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 12> kTypes{{
      {".html", "text/html"},
      {".htm", "text/html"},
      {".js", "text/javascript"},
      {".mjs", "text/javascript"},
      {".css", "text/css"},
      {".json", "application/json"},
      {".wasm", "application/wasm"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".ico", "image/x-icon"},
      {".txt", "text/plain"},
      {".toml", "text/plain"},
  }};
  std::string ext = name.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const auto& [known, type] : kTypes)
    if (ext == known) return std::string(type);
  return "application/octet-stream";
}

}  // namespace boidloop::cli
