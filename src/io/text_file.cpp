#include "io/text_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace boidloop::io {

TextOrError try_read_text(const std::string& path, std::string_view kind) {
  const std::string head = "cannot read '" + path + "': ";
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return {{}, head + "it is a directory, not a " + std::string(kind)};
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    return {{}, head + (err != 0 ? std::strerror(err) : "cannot open the file")};
  }
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) {
    const int err = errno;
    return {{}, head + (err != 0 ? std::strerror(err) : "read failed")};
  }
  return {std::move(text), {}};
}

}  // namespace boidloop::io
