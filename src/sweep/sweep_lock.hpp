#pragma once
// One sweep at a time in an output directory: an exclusive lock on DIR/sweep.lock, held while
// the sweep runs. The system drops it when the process ends, however it ends (even by SIGKILL),
// so a killed sweep never leaves a stale lock behind.

#include <filesystem>

namespace boidloop::sweep {

class SweepLock {
 public:
  /// Takes the lock and writes this process's id into the file. Throws io::ConfigError naming
  /// the directory (and the holder's process id) when another process holds it.
  explicit SweepLock(const std::filesystem::path& dir);
  ~SweepLock();
  SweepLock(const SweepLock&) = delete;
  SweepLock& operator=(const SweepLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace boidloop::sweep
