#include "io/dir_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/errors.hpp"
#include "io/fd.hpp"

namespace boidloop::io {

namespace {

// The process id a holder wrote, or "".
std::string holder_pid(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string pid = n > 0 ? std::string(text, static_cast<std::size_t>(n)) : "";
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid;
}

// True when `fd` is still the file at `path`: a releasing holder may have removed the file
// between our open and our lock, and a lock on a removed file guards nothing.
bool still_linked(int fd, const std::filesystem::path& path) {
  struct stat open_file {
  }, named{};
  if (::fstat(fd, &open_file) != 0 || ::lstat(path.c_str(), &named) != 0) return false;
  return open_file.st_dev == named.st_dev && open_file.st_ino == named.st_ino;
}

}  // namespace

DirLock::DirLock(std::filesystem::path lock_file, const std::string& what,
                 const std::string& holder, bool remove_on_release)
    : path_(std::move(lock_file)), remove_on_release_(remove_on_release) {
  for (;;) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd_ < 0)
      throw EnvironmentError(what + ": cannot create " + path_.string() + ": " +
                             std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const std::string pid = holder_pid(fd_);
      close_fd(fd_);
      throw InputError(what + ": another " + holder +
                       (pid.empty() ? std::string() : " (process " + pid + ")") +
                       " is writing there; wait for it to end, or give another --out");
    }
    if (still_linked(fd_, path_)) break;
    close_fd(fd_);  // taken over from a holder that removed it: lock the new file instead
  }
  const std::string me = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, me.data(), me.size(), 0);
}

DirLock::~DirLock() {
  // Removed while still held, so that no one locks the file in the moment it goes.
  if (remove_on_release_ && fd_ >= 0) ::unlink(path_.c_str());
  close_fd(fd_);  // closing drops the lock
}

}  // namespace boidloop::io
