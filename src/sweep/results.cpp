#include "sweep/results.hpp"

#include <array>

#include "io/summary.hpp"
#include "sweep/point_stats.hpp"

namespace boidloop::sweep {

namespace {

struct Column {
  const char* name;
  const char* pointer;  // into summary.json
};

// The columns after the point's keys; each is a value of summary.json.
constexpr std::array<Column, 47> kColumns{{
    {"status", "/status"},
    {"message", "/message"},
    {"flock", "/analysis/classification/flock"},
    {"boundary", "/analysis/classification/boundary"},
    {"sprocket_m", "/analysis/classification/sprocket_m"},
    {"boundary_rotating", "/analysis/classification/boundary_rotating"},
    {"class_polarization", "/analysis/classification/numbers/polarization"},
    {"class_dispersion", "/analysis/classification/numbers/dispersion"},
    {"class_boid_tangential", "/analysis/classification/numbers/boid_tangential"},
    {"class_angular_momentum", "/analysis/classification/numbers/angular_momentum"},
    {"class_node_tangential", "/analysis/classification/numbers/node_tangential"},
    {"class_border_fraction", "/analysis/classification/numbers/border_fraction"},
    {"class_dominant_m", "/analysis/classification/numbers/dominant_m"},
    {"class_dominant_relative", "/analysis/classification/numbers/dominant_relative"},
    {"class_second_relative", "/analysis/classification/numbers/second_relative"},
    {"class_max_escaped", "/analysis/classification/numbers/max_escaped"},
    {"class_reason", "/analysis/classification/reason"},
    {"window_t_start", "/analysis/window/t_start"},
    {"window_t_end", "/analysis/window/t_end"},
    {"mean_speed", "/analysis/averages/mean_speed"},
    {"polarization", "/analysis/averages/polarization"},
    {"boid_tangential", "/analysis/averages/boid_tangential"},
    {"angular_momentum", "/analysis/averages/angular_momentum"},
    {"dispersion", "/analysis/averages/dispersion"},
    {"node_tangential", "/analysis/averages/node_tangential"},
    {"perimeter_over_2piR", "/analysis/averages/perimeter_over_2piR"},
    {"area_over_piR2", "/analysis/averages/area_over_piR2"},
    {"border_fraction", "/analysis/averages/border_fraction"},
    {"max_spring_strain", "/analysis/averages/max_spring_strain"},
    {"escaped", "/analysis/averages/escaped"},
    {"band_3_7", "/analysis/band_3_7"},
    {"band_10_20", "/analysis/band_10_20"},
    {"dominant_m", "/analysis/dominant_mode/m"},
    {"dominant_amplitude", "/analysis/dominant_mode/amplitude_over_R"},
    {"dominant_relative", "/analysis/dominant_mode/relative"},
    {"growth_3_7", "/analysis/growth_3_7/growth"},
    {"gamma_3_7", "/analysis/growth_3_7/gamma_tR"},
    {"gamma_err_3_7", "/analysis/growth_3_7/gamma_err"},
    {"growth_10_20", "/analysis/growth_10_20/growth"},
    {"gamma_10_20", "/analysis/growth_10_20/gamma_tR"},
    {"gamma_err_10_20", "/analysis/growth_10_20/gamma_err"},
    {"lambda_crit_over_R", "/analysis/linear_theory/lambda_crit_over_R"},
    {"delta_lag_3_7", "/analysis/linear_theory/delta_lag_from_growth_3_7"},
    {"delta_lag_10_20", "/analysis/linear_theory/delta_lag_from_growth_10_20"},
    {"steps", "/steps"},
    {"t", "/t"},
    {"wall_s", "/wall_seconds"},
}};

// The last columns, steps, t and wall_s, come after the point's columns: wall_s stays last.
constexpr std::size_t kTail = 3;

// point, replica, dir, seed and the point's keys, from `params` (as summary.json writes them).
ResultRow head(const SweepSpec& spec, const RunPoint& r, const nlohmann::json& params) {
  ResultRow row;
  row["point"] = r.index;
  row["replica"] = r.replica;
  row["dir"] = r.dir_name;
  row["seed"] = r.params.seed;
  if (!spec.starts.empty()) row["start"] = get_text(r.params, "start");
  for (const auto& v : spec.vary) row[v.key] = params.value(v.key, nlohmann::json());
  for (const auto& d : spec.derived) row[d.key] = params.value(d.key, nlohmann::json());
  return row;
}

std::string csv_cell(const nlohmann::ordered_json& v) {
  if (v.is_null()) return "";
  if (!v.is_string()) return v.dump();
  // One row per line, so that a reader (and --resume) may split the file at line breaks.
  std::string s = v.get<std::string>();
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string out(1, '"');
  for (const char c : s) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

}  // namespace

std::vector<std::string> result_columns(const SweepSpec& spec) {
  std::vector<std::string> cols{"point", "replica", "dir", "seed"};
  if (!spec.starts.empty()) cols.emplace_back("start");
  for (const auto& v : spec.vary) cols.push_back(v.key);
  for (const auto& d : spec.derived) cols.push_back(d.key);
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    if (i == kColumns.size() - kTail)
      for (auto& c : point_columns()) cols.push_back(std::move(c));
    cols.emplace_back(kColumns[i].name);
  }
  return cols;
}

ResultRow result_row(const SweepSpec& spec, const RunPoint& r, const nlohmann::json& summary) {
  ResultRow row = head(spec, r, summary.value("params", io::params_json(r.params)));
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    // The point's columns are known once all its runs are (point_stats.hpp).
    if (i == kColumns.size() - kTail)
      for (const auto& c : point_columns()) row[c] = nullptr;
    const nlohmann::json::json_pointer ptr(kColumns[i].pointer);
    row[kColumns[i].name] = summary.contains(ptr) ? summary.at(ptr) : nlohmann::json();
  }
  return row;
}

ResultRow failed_row(const SweepSpec& spec, const RunPoint& r, const std::string& message) {
  ResultRow row = head(spec, r, io::params_json(r.params));
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    if (i == kColumns.size() - kTail)
      for (const auto& c : point_columns()) row[c] = nullptr;
    row[kColumns[i].name] = nullptr;
  }
  row["status"] = io::to_string(io::RunStatus::failed);
  row["message"] = message;
  return row;
}

std::string csv_header(const SweepSpec& spec) {
  std::string line;
  for (const auto& c : result_columns(spec)) {
    if (!line.empty()) line.push_back(',');
    line += c;
  }
  line.push_back('\n');
  return line;
}

std::string csv_line(const ResultRow& row) {
  std::string line;
  bool first = true;
  for (const auto& [k, v] : row.items()) {
    if (!first) line.push_back(',');
    line += csv_cell(v);
    first = false;
  }
  line.push_back('\n');
  return line;
}

std::string jsonl_line(const ResultRow& row) {
  return row.dump() + "\n";
}

}  // namespace boidloop::sweep
