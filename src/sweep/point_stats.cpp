#include "sweep/point_stats.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/classify.hpp"
#include "io/run_files.hpp"

namespace boidloop::sweep {

namespace {

constexpr std::size_t kLabels = kFlockLabels.size();

std::string label_column(std::string_view label, std::string_view suffix) {
  std::string s = "frac_";
  s += label;
  s += suffix;
  return s;
}

int label_index(const std::string& label) {
  for (std::size_t i = 0; i < kLabels; ++i)
    if (kFlockLabels[i] == label) return static_cast<int>(i);
  return static_cast<int>(kLabels) - 1;  // a label from elsewhere counts as unclassified
}

bool completed(const ResultRow& row) {
  return row.value("status", "") == io::to_string(io::RunStatus::completed) &&
         row.contains("flock") && row["flock"].is_string();
}

// The label counts of one point: all its runs, and those of each start.
struct Tally {
  std::vector<int> all = std::vector<int>(kLabels, 0);
  std::map<std::string, std::vector<int>> by_start;
};

void fill(ResultRow& row, const Tally& t) {
  int n = 0;
  for (const int c : t.all) n += c;
  row["point_runs"] = n;
  for (std::size_t i = 0; i < kLabels; ++i) {
    const auto& name = kFlockLabels[i];
    if (n == 0) {
      row[label_column(name, "")] = row[label_column(name, "_lo")] =
          row[label_column(name, "_hi")] = nullptr;
      continue;
    }
    const Interval w = wilson_interval(t.all[i], n);
    row[label_column(name, "")] = static_cast<double>(t.all[i]) / n;
    row[label_column(name, "_lo")] = w.lo;
    row[label_column(name, "_hi")] = w.hi;
  }
  row["majority"] = majority_label(t.all);
  std::string first;
  bool bistable = false;
  for (const auto& [start, counts] : t.by_start) {
    const std::string m = majority_label(counts);
    if (m.empty() || m.find('/') != std::string::npos) continue;  // a tie: no majority
    if (first.empty()) first = m;
    bistable = bistable || m != first;
  }
  row["bistable"] = bistable;
}

}  // namespace

Interval wilson_interval(int k, int n, double z) {
  const double nn = n, p = k / nn, z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  // At k = 0 and k = n one end is exactly 0 or 1; rounding must not move it outside.
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

std::string majority_label(const std::vector<int>& counts) {
  int most = 0;
  for (const int c : counts) most = std::max(most, c);
  std::string out;
  if (most == 0) return out;
  for (std::size_t i = 0; i < counts.size() && i < kLabels; ++i) {
    if (counts[i] != most) continue;
    if (!out.empty()) out += '/';
    out += kFlockLabels[i];
  }
  return out;
}

std::vector<std::string> point_columns() {
  std::vector<std::string> cols{"point_runs"};
  for (const auto& name : kFlockLabels)
    for (const char* suffix : {"", "_lo", "_hi"}) cols.push_back(label_column(name, suffix));
  cols.emplace_back("majority");
  cols.emplace_back("bistable");
  return cols;
}

void add_point_columns(std::vector<ResultRow>& rows) {
  std::map<int, Tally> tallies;
  for (const ResultRow& row : rows) {
    Tally& t = tallies[row["point"].get<int>()];
    if (!completed(row)) continue;
    const int i = label_index(row["flock"].get<std::string>());
    ++t.all[i];
    if (row.contains("start") && row["start"].is_string()) {
      auto& c = t.by_start[row["start"].get<std::string>()];
      if (c.empty()) c.assign(kLabels, 0);
      ++c[i];
    }
  }
  for (ResultRow& row : rows) fill(row, tallies[row["point"].get<int>()]);
}

}  // namespace boidloop::sweep
