#pragma once
// A directory written as one transaction. Its files go into a fresh staging directory beside the
// target, on the same file system (NAME.staging-PID), which replaces the target by one rename
// only when every file is complete. Killed at any moment, a writer leaves the target as it was
// and, beside it, a directory whose name says it is unfinished.

#include <filesystem>
#include <functional>
#include <string>

namespace boidloop::io {

/// What may stand at the target before the commit.
enum class Existing {
  nothing,  // no target, or an empty directory
  replace,  // also a directory holding only files that `replaceable` accepts: replaced whole
};

class StagedDir {
 public:
  /// Checks `target` and creates its staging directory (and the target's parent when missing).
  /// Throws InputError naming `what` when the target is a symlink or not a directory, holds
  /// files and `existing` is nothing, or holds a file that `replaceable` refuses; throws
  /// EnvironmentError when the staging directory cannot be made (an unwritable --out is found
  /// here, before any work).
  StagedDir(std::filesystem::path target, Existing existing, const std::string& what,
            const std::function<bool(const std::string& name)>& replaceable = {});
  /// Removes the staging directory unless committed (a writer that failed leaves nothing).
  ~StagedDir();
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;

  /// Where the files go until the commit.
  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }

  /// Puts the staging directory in the target's place: a rename onto a missing or empty target,
  /// an atomic exchange with a replaced one (then removed). Syncs the files first, so that after
  /// a crash the target holds either the old files or all of the new ones.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

/// The staging directory's name for `target`: "NAME.staging-PID" beside it.
std::filesystem::path staging_name(const std::filesystem::path& target, long pid);

/// True when `name` is that of a staging directory of a target named `target_name`.
bool is_staging_of(const std::string& name, const std::string& target_name);

}  // namespace boidloop::io
