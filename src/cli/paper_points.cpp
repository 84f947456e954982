#include "cli/paper_points.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include "sweep/point_stats.hpp"

namespace boidloop::cli {

namespace {

double number_or_nan(const nlohmann::json& numbers, const char* key) {
  const auto it = numbers.find(key);
  return it != numbers.end() && it->is_number() ? it->get<double>() : std::nan("");
}

// The rows the sweep library's point statistics read, one per run.
std::vector<sweep::ResultRow> label_rows(const std::vector<PresetRun>& runs) {
  std::vector<sweep::ResultRow> rows;
  for (const PresetRun& run : runs) {
    sweep::ResultRow row;
    row["point"] = run.index;
    row["replica"] = run.replica;
    row["status"] = run.record.status.empty() ? "completed" : run.record.status;
    row["flock"] = run.record.flock;
    const auto start = run.record.params.find("start");
    if (start != run.record.params.end() && start->is_string()) row["start"] = *start;
    rows.push_back(std::move(row));
  }
  sweep::add_point_columns(rows);
  return rows;
}

void add_means(PresetPoint& p, const PresetRun& run) {
  const nlohmann::json& n = run.record.numbers;
  p.polarization += number_or_nan(n, "polarization");
  p.dispersion += number_or_nan(n, "dispersion");
  p.boid_tangential += number_or_nan(n, "boid_tangential");
  p.border_fraction += number_or_nan(n, "border_fraction");
}

void read_point_columns(PresetPoint& p, const sweep::ResultRow& row) {
  p.runs = row["point_runs"].get<int>();
  for (std::size_t i = 0; i < kFlockLabels.size(); ++i) {
    const std::string f = "frac_" + std::string(kFlockLabels[i]);
    p.fraction[i] = row[f].is_number() ? row[f].get<double>() : std::nan("");
    p.lo[i] = row[f + "_lo"].is_number() ? row[f + "_lo"].get<double>() : std::nan("");
    p.hi[i] = row[f + "_hi"].is_number() ? row[f + "_hi"].get<double>() : std::nan("");
  }
  p.majority = row["majority"].get<std::string>();
  p.bistable = row["bistable"].get<bool>();
}

}  // namespace

std::vector<PresetPoint> preset_points(const std::vector<PresetRun>& runs) {
  const std::vector<sweep::ResultRow> rows = label_rows(runs);
  std::map<int, PresetPoint> points;
  std::map<int, int> counted;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const PresetRun& run = runs[i];
    auto [it, fresh] = points.try_emplace(run.index);
    PresetPoint& p = it->second;
    if (fresh) {
      p.index = run.index;
      p.refined = run.refined;
      p.varied = run.varied;
      p.dir = run.record.dir.string();
      read_point_columns(p, rows[i]);
    }
    add_means(p, run);
    ++counted[run.index];
  }
  std::vector<PresetPoint> out;
  for (auto& [index, p] : points) {
    const double n = counted[index];
    for (double* v : {&p.polarization, &p.dispersion, &p.boid_tangential, &p.border_fraction})
      *v /= n;
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<sweep::Bracket> preset_brackets(const std::vector<PresetPoint>& points,
                                            const std::string& key) {
  std::vector<sweep::LabelledPoint> labelled;
  int axis = -1;
  for (const PresetPoint& p : points) {
    sweep::LabelledPoint l{{}, p.majority};
    for (std::size_t k = 0; k < p.varied.size(); ++k) {
      l.values.push_back(p.varied[k].second);
      if (p.varied[k].first == key) axis = static_cast<int>(k);
    }
    labelled.push_back(std::move(l));
  }
  if (labelled.empty()) return {};
  if (axis < 0) throw std::invalid_argument("the preset does not vary " + key);
  return sweep::brackets(labelled, axis);
}

}  // namespace boidloop::cli
