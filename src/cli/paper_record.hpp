#pragma once
// What the figures read from one finished run directory: the labels and numbers of its
// summary.json, the corrugation of its final loop (final_state.csv) and, for Fig. 4, the band
// sums of its timeseries.csv.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/curvature_modes.hpp"

namespace boidloop::cli {

/// One growth fit of summary.json (analysis.growth_3_7 or growth_10_20).
struct GrowthRecord {
  bool growth = false;
  double gamma = 0, gamma_err = 0;  // gamma t_R and its standard error
  double t_start = 0, t_end = 0;    // the fitted window
  std::string reason;               // why there is no growth
};

struct RunRecord {
  std::filesystem::path dir;
  std::string status;     // "completed" (read_run_record refuses any other)
  nlohmann::json params;  // summary.json's params: every key of the run
  std::string flock;      // gas, circulating, bullet or unclassified
  std::string boundary;   // circle, oval, irregular, sprocket or unclassified
  int sprocket_m = 0;
  bool rotating = false;
  nlohmann::json numbers;  // the classification's window means (polarization, ...)
  int dominant_m = 0;      // the shape mode of largest amplitude, m >= 2
  double dominant_relative = 0;
  double band_3_7 = 0, band_10_20 = 0;  // window means of the Fig. 4 band sums
  GrowthRecord growth_3_7, growth_10_20;
  CurvatureMode curvature;    // of the final loop
  nlohmann::json locomotion;  // summary.json's analysis.locomotion (the centroid's MSD and fit)
  double param(const std::string& key) const;
};

/// Reads `dir`/summary.json and `dir`/final_state.csv. Throws std::runtime_error naming the file
/// and the field that is missing, or the run's message when it did not complete.
RunRecord read_run_record(const std::filesystem::path& dir);

/// t, sum_{3..7} A_m/R and sum_{10..20} A_m/R over the run, from `dir`/timeseries.csv.
struct BandSeries {
  std::vector<double> t, band_3_7, band_10_20;
};
BandSeries read_band_series(const std::filesystem::path& dir);

}  // namespace boidloop::cli
