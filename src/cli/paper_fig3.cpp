#include "cli/paper_fig3.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "analysis/linear_theory.hpp"
#include "core/model.hpp"

namespace boidloop::cli {

std::vector<Fig3Set> fig3_sets() {
  return {{3, 1e-3}, {10, 1e-3}, {25, 1e-3}, {10, 1e-2}, {10, 1e-4}};
}

std::vector<double> fig3_betas() {
  return {0.0, 0.8};
}

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

Params params_of(const Fig3Set& s) {
  Params p;
  p.mass_ratio = s.mass_ratio;
  p.alpha_bend = s.alpha_bend;
  return p;
}

// The k where the phase velocity of Eq. (24) equals c: omega^2 = c^2 k^2 gives
// alpha_bend k^2 = mu c^2 - T (1 - beta), Eq. (25) for c = v0. NaN where no k reaches c.
double k_at_speed(const Params& p, double beta, double c) {
  const double num = line_density(p) * c * c - tension(p) * (1 - beta);
  return num >= 0 ? std::sqrt(num / p.alpha_bend) : std::nan("");
}

}  // namespace

CsvTable fig3_phase_velocity_table(int n, double lambda_min, double lambda_max) {
  CsvTable t({"beta_swim", "mass_ratio", "alpha_bend", "lambda_over_R", "kR", "phase_velocity"});
  for (double beta : fig3_betas())
    for (const Fig3Set& s : fig3_sets()) {
      const Params p = params_of(s);
      for (int i = 0; i < n; ++i) {
        const double f = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
        const double lambda = lambda_min * std::pow(lambda_max / lambda_min, f);
        const double k = kTwoPi / lambda;
        t.add({csv_number(beta), csv_number(s.mass_ratio), csv_number(s.alpha_bend),
               csv_number(lambda), csv_number(k), csv_number(theory::phase_velocity(p, k, beta))});
      }
    }
  return t;
}

CsvTable fig3_crossing_table() {
  CsvTable t({"beta_swim", "mass_ratio", "alpha_bend", "k_crit_R", "lambda_crit_over_R",
              "lambda_075_over_R"});
  for (double beta : fig3_betas())
    for (const Fig3Set& s : fig3_sets()) {
      const Params p = params_of(s);
      const double kc = theory::k_crit(p, beta);
      const double k75 = k_at_speed(p, beta, 0.75);
      t.add({csv_number(beta), csv_number(s.mass_ratio), csv_number(s.alpha_bend), csv_number(kc),
             csv_number(kTwoPi / kc), csv_number(kTwoPi / k75)});
    }
  return t;
}

void make_fig3(const PaperContext& ctx) {
  const std::filesystem::path dir = ctx.figure_dir("fig3");
  std::filesystem::create_directories(dir);
  fig3_phase_velocity_table().write(dir / "phase_velocity.csv");
  fig3_crossing_table().write(dir / "crossings.csv");
  run_plot_script(ctx.tools, "plot_fig3.py", {dir.string()});
}

}  // namespace boidloop::cli
