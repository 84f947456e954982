#pragma once
// What the runs of a preset say point by point: the fraction of each flock label over a point's
// replicas and starts with its 95 % interval, the majority label, whether the starts disagree,
// and the changes of majority label along one key (the transition lines of Fig. 2 and of the
// scalings), from the sweep library's own rules (sweep/point_stats.hpp, sweep/refine.hpp).

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "analysis/classify.hpp"
#include "cli/paper_runs.hpp"
#include "sweep/refine.hpp"

namespace boidloop::cli {

struct PresetPoint {
  int index = 0;
  bool refined = false;
  std::vector<std::pair<std::string, double>> varied;
  int runs = 0;  // completed runs, every replica and start
  std::array<double, kFlockLabels.size()> fraction{}, lo{}, hi{};  // in the order of kFlockLabels
  std::string majority;
  bool bistable = false;
  // Means over the point's runs of the numbers the classifier compared.
  double polarization = 0, dispersion = 0, boid_tangential = 0, border_fraction = 0;
  std::string dir;  // the first run's directory
};

/// The points of `runs` in order of their index.
std::vector<PresetPoint> preset_points(const std::vector<PresetRun>& runs);

/// The changes of majority label along `key` (one of the varied keys), row by row.
std::vector<sweep::Bracket> preset_brackets(const std::vector<PresetPoint>& points,
                                            const std::string& key);

}  // namespace boidloop::cli
