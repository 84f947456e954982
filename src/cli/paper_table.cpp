#include "cli/paper_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/input_limits.hpp"
#include "io/text_file.hpp"

namespace boidloop::cli {

CsvTable::CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}

void CsvTable::add(std::vector<std::string> row) {
  if (row.size() != header_.size())
    throw std::invalid_argument("table row of " + std::to_string(row.size()) +
                                " cells for a header of " + std::to_string(header_.size()));
  rows_.push_back(std::move(row));
}

namespace {
void append_line(std::string& out, const std::vector<std::string>& cells) {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    out += cells[i];
  }
  out += '\n';
}
}  // namespace

std::string CsvTable::text() const {
  std::string out;
  append_line(out, header_);
  for (const auto& r : rows_) append_line(out, r);
  return out;
}

void CsvTable::write(const std::filesystem::path& path) const {
  io::write_file_atomic(path, text());
}

std::string csv_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace boidloop::cli

namespace boidloop::cli {

namespace {
std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}
}  // namespace

std::vector<std::vector<double>> read_csv_columns(const std::filesystem::path& path,
                                                  const std::vector<std::string>& names) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path.string() + ": cannot open");
  std::istringstream in(io::read_text(path.string(), "time series", io::kTableLimit));
  std::string line;
  if (!std::getline(in, line)) throw InputError(path.string() + ": empty, no header");
  const std::vector<std::string> header = split_commas(line);
  std::vector<std::size_t> index;
  for (const auto& n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    if (it == header.end()) throw InputError(path.string() + ": no column '" + n + "'");
    index.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  std::vector<std::vector<double>> cols(names.size());
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_commas(line);
    for (std::size_t c = 0; c < index.size(); ++c) {
      const std::string where =
          path.string() + ":" + std::to_string(line_no) + ": column '" + names[c] + "'";
      if (index[c] >= cells.size()) throw InputError(where + " is missing");
      char* end = nullptr;
      const double v = std::strtod(cells[index[c]].c_str(), &end);
      if (end == cells[index[c]].c_str() || *end != '\0')
        throw InputError(where + " = " + io::quote_value(cells[index[c]]) + " is not a number");
      cols[c].push_back(v);
    }
  }
  return cols;
}

}  // namespace boidloop::cli
