#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "core/errors.hpp"
#include "io/fd.hpp"

namespace boidloop::io {

std::filesystem::path temporary_name(const std::filesystem::path& path) {
  auto tmp = path;
  tmp += ".tmp";
  return tmp;
}

int create_temporary(const std::filesystem::path& tmp) {
  // A stale temporary (a killed writer's), or a link planted in its place, goes first: unlink
  // removes a link itself, never what it points to, and O_EXCL | O_NOFOLLOW then refuses any
  // file that appears in between.
  if (::unlink(tmp.c_str()) != 0 && errno != ENOENT) return -1;
  int fd = -1;
  do {
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  } while (fd < 0 && errno == EINTR);
  return fd;
}

void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    std::filesystem::remove(tmp, ec);
    throw EnvironmentError("cannot write " + path.string() + ": " + reason);
  }
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  const auto tmp = temporary_name(path);
  int fd = create_temporary(tmp);
  if (fd < 0) throw EnvironmentError("cannot write " + path.string() + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string reason = std::strerror(errno);
      close_fd(fd);
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw EnvironmentError("cannot write " + path.string() + ": " + reason);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    const std::string reason = std::strerror(errno);
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw EnvironmentError("cannot write " + path.string() + ": " + reason);
  }
  commit_file(tmp, path);
}

}  // namespace boidloop::io
