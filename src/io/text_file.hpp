#pragma once
// Reading an input file with one set of checks and messages: a whole text input (a config, a sweep
// file, a state CSV, a summary.json), and the opening that the binary formats (checkpoints, GSD
// trajectories) share. Only regular files are read, each up to the limit of its kind
// (io/input_limits.hpp), and a FIFO is never waited on.

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include "core/errors.hpp"
#include "io/input_limits.hpp"

namespace boidloop::io {

/// A file opened for reading: a regular file of at most the limit given, or why not. Closes the
/// descriptor when destroyed unless release() took it.
class InputFile {
 public:
  /// Opens `path` without blocking (a FIFO would block until written to), then refuses a directory,
  /// a FIFO, a device or a socket, and a file of more than `limit` bytes. `kind` names what the
  /// file should be ("config file") in error().
  InputFile(const std::string& path, std::string_view kind, std::uint64_t limit);
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile();

  /// Why the file cannot be read ("it is a directory, not a config file", "No such file or
  /// directory", ...), without the path; "" when it is open.
  const std::string& error() const { return error_; }
  /// True when the file was opened and then refused (not a regular file, too large); false when
  /// the system could not open it (error() is then its reason, e.g. "Permission denied").
  bool refused() const { return refused_; }
  int fd() const { return fd_; }
  /// The size fstat() gave when the file was opened.
  std::uint64_t size() const { return size_; }
  /// The descriptor, which the caller now closes.
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_ = -1;
  std::uint64_t size_ = 0;
  std::string error_;
  bool refused_ = false;
};

/// "16 MiB" for a whole number of KiB, MiB, GiB or TiB, else "2560001024 bytes (2.4 GiB)" (or
/// "300 bytes"): sizes and limits in messages.
std::string describe_size(std::uint64_t bytes);

/// The reason for a file of `size` bytes over `limit`: "S, more than the L a <kind> may have",
/// S always in bytes ("17179869184 bytes (16.0 GiB)"), L as describe_size gives it.
std::string too_large(std::uint64_t size, std::uint64_t limit, std::string_view kind);

/// `value` in single quotes, for a message; control characters as \xNN. A value longer than
/// `limit` bytes is cut there (at a character boundary), with "..." and its whole length:
/// 'abcd...' (10485760 bytes).
std::string quote_value(std::string_view value, std::size_t limit = kQuoteLimit);

/// The contents of a file, or why it could not be read.
struct TextOrError {
  std::string text;
  std::string error;  // "" when read
};

/// Reads the file at `path`, at most `limit` bytes (InputFile), refusing one that starts like a
/// binary format (a GSD file, a PNG image, ...); `kind` names what it should be ("config file") in
/// the message, which starts "cannot read '<path>': ".
TextOrError try_read_text(const std::string& path, std::string_view kind,
                          std::uint64_t limit = kTextLimit);

/// The same, throwing Error (an InputError: ConfigError, FormatError) with that message.
template <class Error = InputError>
std::string read_text(const std::string& path, std::string_view kind,
                      std::uint64_t limit = kTextLimit) {
  TextOrError r = try_read_text(path, kind, limit);
  if (!r.error.empty()) throw Error(r.error);
  return std::move(r.text);
}

/// Reads from `fd` at `offset` until `out` holds `size` bytes; false at an early end of the file
/// (errno 0) or on an error (errno set).
bool read_exactly(int fd, char* out, std::size_t size, std::uint64_t offset);

}  // namespace boidloop::io
