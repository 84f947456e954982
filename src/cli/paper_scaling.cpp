#include "cli/paper_scaling.hpp"

#include <cmath>
#include <filesystem>
#include <set>

namespace boidloop::cli {

namespace fs = std::filesystem;

std::vector<ScalingPoint> scaling_points(const std::vector<sweep::Bracket>& brackets,
                                         const std::string& below, const std::string& above) {
  std::vector<ScalingPoint> out;
  std::set<std::vector<double>> seen;
  for (const sweep::Bracket& b : brackets) {
    const bool fits = below.empty() ? b.above == above : b.below == below;
    if (!fits || !seen.insert(b.row).second) continue;
    out.push_back({b.row.at(0), b.lo, b.hi});
  }
  return out;
}

void add_scaling_rows(CsvTable& t, const std::string& kind, const std::string& key,
                      const std::vector<ScalingPoint>& points) {
  for (const ScalingPoint& p : points)
    t.add({kind, key, csv_number(p.value), csv_number(p.lo), csv_number(p.hi)});
}

void add_fit_row(CsvTable& t, const std::string& kind, const std::string& key,
                 const PowerLawFit& fit, double paper_exponent) {
  std::string contains;
  if (!std::isnan(paper_exponent) && fit.ok)
    contains.push_back(
        fit.exponent_lo <= paper_exponent && paper_exponent <= fit.exponent_hi ? '1' : '0');
  const double nan = std::nan("");
  const auto value = [&](double v) { return csv_number(fit.ok ? v : nan); };
  t.add({kind, key, std::to_string(fit.n), value(fit.exponent), value(fit.exponent_err),
         value(fit.exponent_lo), value(fit.exponent_hi), value(fit.prefactor), value(fit.chi2),
         csv_number(paper_exponent), contains, fit.reason});
}

namespace {

struct Scaling {
  std::string preset, kind, key;
  std::string below, above;  // which transition (scaling_points)
  double paper_exponent;
};

}  // namespace

void make_scaling(const PaperContext& ctx) {
  const std::vector<Scaling> scalings{
      {"scaling_n", "gas_circulating", "n_boids", "gas", "", -0.5},
      {"scaling_mass", "circulating_bullet", "mass_ratio", "", "bullet", std::nan("")}};
  CsvTable transitions({"kind", "key", "value", "d_align_lo", "d_align_hi"});
  CsvTable fits({"kind", "key", "n", "exponent", "exponent_err", "exponent_lo", "exponent_hi",
                 "prefactor", "chi2", "paper_exponent", "contains_paper", "reason"});
  for (const Scaling& s : scalings) {
    const std::vector<PresetPoint> points = preset_points(run_preset(ctx, s.preset));
    const std::vector<ScalingPoint> found =
        scaling_points(preset_brackets(points, "d_align"), s.below, s.above);
    add_scaling_rows(transitions, s.kind, s.key, found);
    std::vector<double> x, lo, hi;
    for (const ScalingPoint& p : found)
      x.push_back(p.value), lo.push_back(p.lo), hi.push_back(p.hi);
    add_fit_row(fits, s.kind, s.key, fit_power_law(x, lo, hi), s.paper_exponent);
  }
  const fs::path dir = ctx.figure_dir("scaling");
  fs::create_directories(dir);
  transitions.write(dir / "transitions.csv");
  fits.write(dir / "fits.csv");
  run_plot_script(ctx.tools, "plot_scaling.py", {dir.string()});
}

}  // namespace boidloop::cli
