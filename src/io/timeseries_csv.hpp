#pragma once
// timeseries.csv: one row per sample, the observables of analysis/observables.hpp. The columns
// after step and t are sample_columns(), which each trajectory frame also logs (log/<name>), so
// that the two files hold the same numbers under the same names.

#include <string>
#include <string_view>
#include <vector>

#include "analysis/timeseries.hpp"

namespace boidloop::io {

/// One observable of a sample: its column name, its value, and whether it counts something
/// (written as an integer in the CSV; every value is exact as a double).
struct SampleColumn {
  std::string_view name;
  double value = 0;
  bool integer = false;
};

/// The observables of `s` in the order of timeseries.csv's columns after step and t:
/// mean_speed, polarization, ..., node_spin, loop_crossed.
std::vector<SampleColumn> sample_columns(const ClassifySample& s);

/// The header line (without newline): step,t,mean_speed,polarization,...
std::string timeseries_header();

/// Header and one row per sample, numbers in shortest round-trip form.
std::string timeseries_to_csv(const TimeSeries& ts);

}  // namespace boidloop::io
