#include "sweep/sweep_lock.hpp"

#include "io/run_files.hpp"

namespace boidloop::sweep {

SweepLock::SweepLock(const std::filesystem::path& dir)
    : lock_(io::SweepFiles(dir).lock(), "--out " + dir.string(), "sweep", false) {}

}  // namespace boidloop::sweep
