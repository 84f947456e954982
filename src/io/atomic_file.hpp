#pragma once
// Files appear whole or not at all: content goes to a temporary name beside the target, then a
// rename, which POSIX makes atomic within one directory.

#include <filesystem>
#include <string_view>

namespace boidloop::io {

/// Writes `content` to `path` through "path.tmp" and a rename. Throws EnvironmentError naming the
/// path and the system's reason; on failure no file at `path` is changed and the temporary is gone.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// The temporary name write_file_atomic uses for `path` (for writers that stream, e.g. GSD).
std::filesystem::path temporary_name(const std::filesystem::path& path);

/// Creates the temporary `tmp` for writing, new: a file or link already there is removed first,
/// and none is followed. Returns the descriptor, or -1 with errno set.
int create_temporary(const std::filesystem::path& tmp);

/// Renames `tmp` onto `path`, or removes `tmp` and throws naming both.
void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& path);

}  // namespace boidloop::io
