#pragma once
// File descriptors of the POSIX calls (open, pipe) that io and render hold.

#include <unistd.h>

namespace boidloop::io {

/// Closes `fd` when it is open (>= 0) and marks it closed (-1); a second call does nothing. Any
/// error of close() is ignored: for a descriptor whose data must reach the file, check close()
/// itself.
inline void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace boidloop::io
