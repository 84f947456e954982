#include "io/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "io/fd.hpp"
#include "io/gsd_file.hpp"  // binary_format

namespace boidloop::io {

namespace {

// What a file that is not a regular one is, for messages.
std::string_view special_kind(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string strerror_text(int err) {
  return err != 0 ? std::strerror(err) : "cannot open the file";
}

// The first bytes looked at for a binary format, read before any memory is reserved for the rest.
constexpr std::size_t kHeadBytes = 4096;

}  // namespace

InputFile::InputFile(const std::string& path, std::string_view kind, std::uint64_t limit) {
  do {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  } while (fd_ < 0 && errno == EINTR);
  if (fd_ < 0) {
    error_ = strerror_text(errno);
    return;
  }
  struct stat st {};
  refused_ = true;
  if (::fstat(fd_, &st) != 0) {
    refused_ = false;
    error_ = strerror_text(errno);
  } else if (S_ISDIR(st.st_mode)) {
    error_ = "it is a directory, not a " + std::string(kind);
  } else if (!S_ISREG(st.st_mode)) {
    error_ = "it is ";
    error_ += special_kind(st.st_mode);
    error_ += ", not a " + std::string(kind) + " (only regular files are read)";
  } else if (static_cast<std::uint64_t>(st.st_size) > limit) {
    error_ = too_large(static_cast<std::uint64_t>(st.st_size), limit, kind);
  } else {
    refused_ = false;
    size_ = static_cast<std::uint64_t>(st.st_size);
    // A regular file never blocks; reads after this are ordinary ones.
    const int flags = ::fcntl(fd_, F_GETFL);
    if (flags >= 0) ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
    return;
  }
  close_fd(fd_);
}

InputFile::~InputFile() {
  close_fd(fd_);
}

namespace {

// "2560001024 bytes (2.4 GiB)" (or "300 bytes"); `whole` gives "16 MiB" for a whole number of
// units.
std::string size_text(std::uint64_t bytes, bool whole) {
  static constexpr std::array<const char*, 4> kUnits{"KiB", "MiB", "GiB", "TiB"};
  if (bytes < kKiB) return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
  std::size_t unit = 0;
  std::uint64_t scale = kKiB;
  while (unit + 1 < kUnits.size() && bytes >= scale * kKiB) {
    scale *= kKiB;
    ++unit;
  }
  if (whole && bytes % scale == 0) return std::to_string(bytes / scale) + " " + kUnits[unit];
  std::array<char, 32> scaled{};
  std::snprintf(scaled.data(), scaled.size(), "%.1f", static_cast<double>(bytes) / scale);
  std::string out = std::to_string(bytes);
  out += " bytes (";
  out += scaled.data();
  out += ' ';
  out += kUnits[unit];
  out += ')';
  return out;
}

}  // namespace

std::string describe_size(std::uint64_t bytes) {
  return size_text(bytes, true);
}

std::string too_large(std::uint64_t size, std::uint64_t limit, std::string_view kind) {
  std::string out = size_text(size, false);
  out += ", more than the ";
  out += describe_size(limit);
  out += " a ";
  out += kind;
  out += " may have";
  return out;
}

std::string quote_value(std::string_view value, std::size_t limit) {
  std::size_t shown = value.size();
  if (shown > limit) {
    shown = limit;
    // Not inside a UTF-8 sequence: back up over continuation bytes.
    while (shown > 0 && (static_cast<unsigned char>(value[shown]) & 0xc0) == 0x80) --shown;
  }
  std::string out(1, '\'');
  for (const char c : value.substr(0, shown)) {
    const auto b = static_cast<unsigned char>(c);
    if (b < 0x20 || b == 0x7f) {
      std::array<char, 8> esc{};
      std::snprintf(esc.data(), esc.size(), "\\x%02x", b);
      out += esc.data();
    } else {
      out += c;
    }
  }
  if (shown < value.size()) {
    out += "...' (";
    out += std::to_string(value.size());
    out += " bytes)";
  } else {
    out += '\'';
  }
  return out;
}

bool read_exactly(int fd, char* out, std::size_t size, std::uint64_t offset) {
  while (size > 0) {
    const ssize_t r = ::pread(fd, out, size, static_cast<off_t>(offset));
    if (r < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (r == 0) {
      errno = 0;
      return false;
    }
    out += r;
    size -= static_cast<std::size_t>(r);
    offset += static_cast<std::uint64_t>(r);
  }
  return true;
}

TextOrError try_read_text(const std::string& path, std::string_view kind, std::uint64_t limit) {
  std::string head = "cannot read '";  // piece by piece: GCC 12 sees a false overlap otherwise
  head += path;
  head += "': ";
  InputFile in(path, kind, limit);
  if (!in.error().empty()) return {{}, head + in.error()};

  // Up to limit + 1 bytes: one more than the limit means the file grew while it was read. The
  // first bytes are checked for a binary format before memory is reserved for the rest.
  std::string text;
  bool head_checked = false;
  const auto binary = [&]() {
    head_checked = true;
    const std::string_view format = binary_format(text);
    if (format.empty()) return std::string();
    std::string why = "not a ";
    why += kind;
    why += ": it is ";
    why += format;
    return why;
  };
  std::array<char, 64 * 1024> buf{};
  while (true) {
    const std::uint64_t room = limit + 1 - text.size();
    const auto want = static_cast<std::size_t>(std::min<std::uint64_t>(buf.size(), room));
    const ssize_t r = ::read(in.fd(), buf.data(), want);
    if (r < 0) {
      if (errno == EINTR) continue;
      return {{}, head + strerror_text(errno)};
    }
    if (r == 0) break;
    text.append(buf.data(), static_cast<std::size_t>(r));
    if (text.size() > limit) {
      std::string why = "it grew past the ";
      why += describe_size(limit);
      why += " a ";
      why += kind;
      why += " may have while it was read";
      return {{}, head + why};
    }
    if (!head_checked && text.size() >= kHeadBytes) {
      if (std::string why = binary(); !why.empty()) return {{}, head + why};
      text.reserve(static_cast<std::size_t>(std::max<std::uint64_t>(in.size(), text.size())));
    }
  }
  if (!head_checked) {
    if (std::string why = binary(); !why.empty()) return {{}, head + why};
  }
  return {std::move(text), {}};
}

}  // namespace boidloop::io
