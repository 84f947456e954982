#pragma once
// results.csv and results.jsonl on disk: whole rows appended and fsync'ed one at a time, a torn
// last line (a sweep killed while writing it) dropped on reopening, and at the end one sorted
// table written atomically.

#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sweep/results.hpp"

namespace boidloop::sweep {

/// (point, replica)
using RunKey = std::pair<int, int>;

/// One append-only table file: CSV (with a header line) or JSON lines.
class ResultsFile {
 public:
  enum class Kind { csv, jsonl };

  /// Opens or creates `path`. An existing file loses a last line without its '\n'; a CSV's header
  /// must equal `header` (else io::ConfigError: the sweep changed). Throws std::runtime_error
  /// when the file cannot be written.
  ResultsFile(std::filesystem::path path, Kind kind, std::string header);
  ~ResultsFile();
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  /// Whether a row of (point, replica) is in the file.
  bool has(const RunKey& key) const { return keys_.count(key) != 0; }

  /// Appends the row as one write and fsyncs.
  void append(const ResultRow& row);

  /// Rewrites the file (to NAME.tmp, fsync, rename) with one row per key of `order`, in that
  /// order: the last row written for each key, so that a retried run replaces its earlier row.
  void finish(const std::vector<RunKey>& order);

  /// Rewrites the file the same way with `rows`, in their order.
  void finish_rows(const std::vector<ResultRow>& rows);

  /// A JSON lines file's rows: the last one of each key of `order`, in that order.
  std::vector<ResultRow> last_rows(const std::vector<RunKey>& order) const;

  /// The rows now in the file, in file order (CSV lines without '\n', or JSON texts).
  std::vector<std::string> lines() const;

  const std::filesystem::path& path() const { return path_; }

 private:
  void write_all(const std::string& text);
  void replace_with(const std::string& text);
  RunKey key_of(const std::string& line) const;

  std::filesystem::path path_;
  Kind kind_;
  std::string header_;
  int fd_ = -1;
  std::set<RunKey> keys_;
};

}  // namespace boidloop::sweep
