#include "sweep/sweep_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/errors.hpp"
#include "io/config.hpp"
#include "io/fd.hpp"
#include "io/run_files.hpp"

namespace boidloop::sweep {

SweepLock::SweepLock(const std::filesystem::path& dir) {
  const std::filesystem::path path = io::SweepFiles(dir).lock();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw EnvironmentError("--out " + dir.string() + ": cannot create " + path.string() + ": " +
                           std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char holder[32] = {};
    const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    std::string pid = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : "";
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    io::close_fd(fd_);
    throw io::ConfigError("--out " + dir.string() + ": another sweep" +
                          (pid.empty() ? std::string() : " (process " + pid + ")") +
                          " is writing there; wait for it to end, or give another --out");
  }
  const std::string me = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, me.data(), me.size(), 0);
}

SweepLock::~SweepLock() {
  io::close_fd(fd_);  // closing drops the lock
}

}  // namespace boidloop::sweep
