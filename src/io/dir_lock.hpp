#pragma once
// One writer at a time: an exclusive lock (flock) on a lock file, which holds the holder's
// process id. The system drops the lock when the process ends, however it ends (even by
// SIGKILL), so a killed writer never leaves a stale lock: a later one takes the file over.

#include <filesystem>
#include <string>

namespace boidloop::io {

class DirLock {
 public:
  /// Takes the lock on `lock_file` (created when missing) and writes this process's id into it.
  /// Throws InputError "`what`: another `holder` (process PID) is writing there; ..." when
  /// another process holds it, and EnvironmentError when the file cannot be created. With
  /// `remove_on_release` the file goes when the lock is released (a run's lock beside its
  /// directory); without, it stays (a sweep's lock inside its own directory).
  DirLock(std::filesystem::path lock_file, const std::string& what, const std::string& holder,
          bool remove_on_release);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  bool remove_on_release_;
  int fd_ = -1;
};

}  // namespace boidloop::io
