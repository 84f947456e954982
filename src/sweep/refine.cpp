#include "sweep/refine.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace boidloop::sweep {

std::vector<Bracket> brackets(const std::vector<LabelledPoint>& points, int axis) {
  std::vector<std::vector<double>> rows;  // in the order of their first point
  std::map<std::vector<double>, std::vector<std::pair<double, std::string>>> lines;
  for (const LabelledPoint& p : points) {
    std::vector<double> row = p.values;
    row.erase(row.begin() + axis);
    auto [it, fresh] = lines.try_emplace(row);
    if (fresh) rows.push_back(row);
    it->second.emplace_back(p.values[axis], p.majority);
  }
  std::vector<Bracket> out;
  for (const auto& row : rows) {
    auto& line = lines[row];
    std::sort(line.begin(), line.end());
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
      // A point without a label ends no bracket: the change lies on one side of it or the other.
      if (!line[i].second.empty() && !line[i + 1].second.empty() &&
          line[i].second != line[i + 1].second)
        out.push_back({row, line[i].first, line[i + 1].first, line[i].second, line[i + 1].second});
  }
  return out;
}

std::vector<std::vector<double>> refine_round(const std::vector<LabelledPoint>& points, int axis,
                                              double until_factor, double (*round_value)(double)) {
  std::vector<std::vector<double>> out;
  for (const Bracket& b : brackets(points, axis)) {
    if (b.hi <= b.lo * until_factor) continue;  // bracketed
    double mid = std::sqrt(b.lo * b.hi);
    if (round_value != nullptr) mid = round_value(mid);
    if (!(mid > b.lo && mid < b.hi)) continue;  // no value left between them
    std::vector<double> values = b.row;
    values.insert(values.begin() + axis, mid);
    out.push_back(std::move(values));
  }
  return out;
}

}  // namespace boidloop::sweep
