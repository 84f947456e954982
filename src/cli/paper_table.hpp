#pragma once
// The data files of `boidloop paper`: small CSV tables (a header, then one line per row) that the
// plotting scripts read, written atomically so that a figure is never drawn from half a table.

#include <filesystem>
#include <string>
#include <vector>

namespace boidloop::cli {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header);
  /// Appends a row; throws std::invalid_argument when it has not as many cells as the header.
  void add(std::vector<std::string> row);
  /// The table as text: cells joined by commas, lines ending in '\n'.
  std::string text() const;
  /// Writes text() to `path` atomically (NAME.tmp, then rename).
  void write(const std::filesystem::path& path) const;
  std::size_t rows() const { return rows_.size(); }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

/// A number for a table: 10 significant digits ("%.10g"); "nan" and "inf" as such.
std::string csv_number(double v);

}  // namespace boidloop::cli

namespace boidloop::cli {

/// The named columns of a CSV file with a header line, as numbers, in the order of `names`.
/// Throws std::runtime_error naming the file and the column or line that is missing or not a
/// number.
std::vector<std::vector<double>> read_csv_columns(const std::filesystem::path& path,
                                                  const std::vector<std::string>& names);

}  // namespace boidloop::cli
