#pragma once
// `boidloop paper locomotion`: the loop as a swimmer. Circulating, bullet and noisy flocks
// (configs/paper/locomotion.toml: four cases, 3 seeds, 200 t_R, d_self_repel = 0.03 so that no
// loop passes through itself) and the mean-squared displacement of the node centroid against lag
// with its persistent-walk fit (analysis/msd.hpp, from each run's summary.json).
// docs/studies/locomotion.md reads them.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/paper_figure.hpp"
#include "cli/paper_table.hpp"

namespace boidloop::cli {

/// The row of runs.csv for one run: case, replica, flock, then summary.json's locomotion numbers
/// (mean centroid speed, net displacement, rotation rate, the fit's tau_p, v_p, D_eff and whether
/// it holds, with its reason); an absent number is empty.
std::vector<std::string> locomotion_row(const std::string& name, int replica,
                                        const std::string& flock, const nlohmann::json& loco);

/// Runs the preset, writes DIR/locomotion/runs.csv (locomotion_row of every run) and msd.csv
/// (case, replica, lag, msd), then locomotion.png (scripts/paper/plot_locomotion.py).
void make_locomotion(const PaperContext& ctx);

}  // namespace boidloop::cli
