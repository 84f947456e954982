#include "cli/state_diagram.hpp"

#include <stdexcept>

namespace boidloop::cli {

void check_diagram_shape(const std::string& panel, const std::vector<PresetRun>& runs) {
  for (const PresetRun& run : runs)
    if (run.varied.size() != 2 || run.varied[1].first != "d_align")
      throw std::invalid_argument(panel +
                                  ": a state diagram's preset varies two keys, d_align the second");
}

CsvTable diagram_table(const std::string& panel, const std::vector<PresetPoint>& points) {
  std::vector<std::string> header{"panel", "x_key", "y_key", "x", "y", "refined", "runs"};
  for (const auto& label : kFlockLabels)
    for (const char* suffix : {"", "_lo", "_hi"}) {
      std::string column = "frac_";
      column += label;
      column += suffix;
      header.push_back(std::move(column));
    }
  for (const char* c : {"majority", "bistable", "polarization", "dispersion", "boid_tangential",
                        "border_fraction", "dir"})
    header.emplace_back(c);
  CsvTable t(header);
  for (const PresetPoint& p : points) {
    std::vector<std::string> row{panel,
                                 "d_align",
                                 p.varied.at(0).first,
                                 csv_number(p.varied.at(1).second),
                                 csv_number(p.varied.at(0).second),
                                 p.refined ? "1" : "0",
                                 std::to_string(p.runs)};
    for (std::size_t i = 0; i < kFlockLabels.size(); ++i)
      for (const double v : {p.fraction[i], p.lo[i], p.hi[i]}) row.push_back(csv_number(v));
    for (std::string cell : {p.majority, std::string(p.bistable ? "1" : "0"),
                             csv_number(p.polarization), csv_number(p.dispersion),
                             csv_number(p.boid_tangential), csv_number(p.border_fraction), p.dir})
      row.push_back(std::move(cell));
    t.add(std::move(row));
  }
  return t;
}

CsvTable diagram_transitions(const std::string& panel, const std::vector<PresetPoint>& points) {
  CsvTable t({"panel", "y_key", "y", "below", "above", "x_lo", "x_hi", "factor"});
  const std::string y_key = points.empty() ? "" : points.front().varied.at(0).first;
  for (const sweep::Bracket& b : preset_brackets(points, "d_align"))
    t.add({panel, y_key, csv_number(b.row.at(0)), b.below, b.above, csv_number(b.lo),
           csv_number(b.hi), csv_number(b.hi / b.lo)});
  return t;
}

}  // namespace boidloop::cli
