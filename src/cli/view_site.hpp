#pragma once
// The files `boidloop view` serves, read once at start into memory: a request never touches the
// disk, so no request path can reach a file outside the root, and a file changed or removed
// while serving changes nothing.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace boidloop::cli {

/// One file of the page: its bytes and the Content-Type it is served with.
struct SiteFile {
  std::string bytes;
  std::string mime;
};

/// The most a site may hold: the viewer's page is a few files of under 1 MB, so a root above
/// these limits is the wrong directory (a home directory, /), not a bigger page.
inline constexpr std::size_t kMaxSiteFiles = 1000;
inline constexpr std::uintmax_t kMaxSiteBytes = std::uintmax_t{64} << 20;

/// The files of a root by URL path ("/index.html", "/sub/a.js").
class Site {
 public:
  /// Reads every regular file under `root`, recursively. Skipped: names starting with '.'
  /// (hidden, never part of the page), links whose target is outside the root, links to
  /// directories, and anything that is not a regular file. Throws InputError (naming --root)
  /// when the root holds more than kMaxSiteFiles files or kMaxSiteBytes bytes, and
  /// EnvironmentError when a file cannot be read.
  static Site load(const std::filesystem::path& root);

  /// The file for a request path; "/" and any path ending in '/' mean its index.html. nullptr
  /// when there is none: only the exact paths of the files loaded match, so "..", "//" or a
  /// path that does not start with '/' never do.
  const SiteFile* find(std::string_view path) const;

  std::size_t size() const { return files_.size(); }

  /// The links under the root that load() skipped because their target is outside it.
  const std::vector<std::filesystem::path>& links_outside() const { return links_outside_; }

 private:
  std::map<std::string, SiteFile, std::less<>> files_;
  std::vector<std::filesystem::path> links_outside_;
};

/// The Content-Type for a file name, by its extension; application/octet-stream when unknown.
std::string mime_type(const std::filesystem::path& name);

}  // namespace boidloop::cli
