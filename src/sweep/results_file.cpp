#include "sweep/results_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/config.hpp"
#include "io/fd.hpp"
#include "io/input_limits.hpp"
#include "io/text_file.hpp"

namespace boidloop::sweep {

namespace fs = std::filesystem;

namespace {

// The file's text, "" when there is none yet.
std::string read_all(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) return {};
  return io::read_text(path.string(), "results table", io::kTableLimit);
}

[[noreturn]] void system_error(const fs::path& path, const char* what) {
  throw EnvironmentError("cannot " + std::string(what) + " " + path.string() + ": " +
                         std::strerror(errno));
}

void sync_dir(const fs::path& dir) {
  int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) ::fsync(fd);
  io::close_fd(fd);
}

}  // namespace

ResultsFile::ResultsFile(fs::path path, Kind kind, std::string header)
    : path_(std::move(path)), kind_(kind), header_(std::move(header)) {
  std::string text = read_all(path_);
  // A row is only ever written whole; text after the last '\n' is a torn write.
  const auto last = text.rfind('\n');
  const std::size_t keep = last == std::string::npos ? 0 : last + 1;
  const bool torn = keep != text.size();
  text.resize(keep);
  if (kind_ == Kind::csv && !text.empty() && text.substr(0, text.find('\n') + 1) != header_)
    throw io::ConfigError(path_.string() +
                          ": its header is not that of this sweep file (different varied or "
                          "derived keys); continue with the sweep file it was started from, or "
                          "use a new --out");
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) system_error(path_, "open");
  if (torn && ::ftruncate(fd_, static_cast<off_t>(keep)) != 0) system_error(path_, "truncate");
  if (kind_ == Kind::csv && text.empty()) write_all(header_);
  for (const auto& line : lines()) keys_.insert(key_of(line));
}

ResultsFile::~ResultsFile() {
  io::close_fd(fd_);
}

void ResultsFile::write_all(const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) system_error(path_, "append to");
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0) system_error(path_, "sync");
}

RunKey ResultsFile::key_of(const std::string& line) const {
  if (kind_ == Kind::jsonl) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.contains("point") || !j.contains("replica"))
      throw io::ConfigError(path_.string() +
                            ": a line is not a results row: " + line.substr(0, 80));
    return {j["point"].get<int>(), j["replica"].get<int>()};
  }
  // point and replica are the first two columns, integers without quotes.
  const auto c1 = line.find(',');
  const auto c2 = c1 == std::string::npos ? c1 : line.find(',', c1 + 1);
  try {
    if (c2 == std::string::npos) throw std::invalid_argument("columns");
    return {std::stoi(line.substr(0, c1)), std::stoi(line.substr(c1 + 1, c2 - c1 - 1))};
  } catch (const std::exception&) {
    throw io::ConfigError(path_.string() + ": a line is not a results row: " + line.substr(0, 80));
  }
}

std::vector<std::string> ResultsFile::lines() const {
  const std::string text = read_all(path_);
  std::vector<std::string> out;
  std::size_t pos = 0;
  if (kind_ == Kind::csv) pos = std::min(text.size(), header_.size());
  while (pos < text.size()) {
    const auto end = text.find('\n', pos);
    if (end == std::string::npos) break;
    if (end > pos) out.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  return out;
}

void ResultsFile::append(const ResultRow& row) {
  write_all(kind_ == Kind::csv ? csv_line(row) : jsonl_line(row));
  keys_.insert({row["point"].get<int>(), row["replica"].get<int>()});
}

void ResultsFile::finish(const std::vector<RunKey>& order) {
  std::map<RunKey, std::string> last;
  for (auto& line : lines()) {
    const RunKey k = key_of(line);
    last[k] = std::move(line);
  }
  std::string text = kind_ == Kind::csv ? header_ : std::string();
  for (const RunKey& k : order)
    if (const auto it = last.find(k); it != last.end()) text += it->second + "\n";
  replace_with(text);
}

void ResultsFile::finish_rows(const std::vector<ResultRow>& rows) {
  std::string text = kind_ == Kind::csv ? header_ : std::string();
  for (const ResultRow& row : rows) text += kind_ == Kind::csv ? csv_line(row) : jsonl_line(row);
  replace_with(text);
  keys_.clear();
  for (const ResultRow& row : rows)
    keys_.insert({row["point"].get<int>(), row["replica"].get<int>()});
}

std::vector<ResultRow> ResultsFile::last_rows(const std::vector<RunKey>& order) const {
  std::map<RunKey, ResultRow> last;
  for (const auto& line : lines()) {
    if (kind_ != Kind::jsonl) throw std::logic_error("last_rows reads JSON lines");
    last[key_of(line)] = ResultRow::parse(line);
  }
  std::vector<ResultRow> out;
  for (const RunKey& k : order)
    if (const auto it = last.find(k); it != last.end()) out.push_back(std::move(it->second));
  return out;
}

void ResultsFile::replace_with(const std::string& text) {
  const fs::path tmp = io::temporary_name(path_);
  int fd = io::create_temporary(tmp);
  if (fd < 0) system_error(tmp, "write");
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      io::close_fd(fd);
      system_error(tmp, "write");
    }
    done += static_cast<std::size_t>(n);
  }
  ::fsync(fd);
  io::close_fd(fd);
  io::commit_file(tmp, path_);
  sync_dir(path_.parent_path());
  // Later appends go to the new file.
  io::close_fd(fd_);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC | O_NOFOLLOW);
  if (fd_ < 0) system_error(path_, "open");
}

}  // namespace boidloop::sweep
