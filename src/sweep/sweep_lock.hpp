#pragma once
// One sweep at a time in an output directory: an exclusive lock on DIR/sweep.lock, held while
// the sweep runs (io::DirLock). The system drops it when the process ends, however it ends (even
// by SIGKILL), so a killed sweep never leaves a stale lock behind.

#include <filesystem>

#include "io/dir_lock.hpp"

namespace boidloop::sweep {

class SweepLock {
 public:
  /// Takes the lock and writes this process's id into the file. Throws InputError naming the
  /// directory (and the holder's process id) when another process holds it.
  explicit SweepLock(const std::filesystem::path& dir);

 private:
  io::DirLock lock_;
};

}  // namespace boidloop::sweep
