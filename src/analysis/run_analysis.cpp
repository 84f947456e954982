#include "analysis/run_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "analysis/linear_theory.hpp"

namespace boidloop {

namespace {

WindowMeans window_means(std::span<const ClassifySample> w) {
  WindowMeans m;
  if (w.empty()) return m;
  m.t_start = w.front().t, m.t_end = w.back().t;
  m.n_samples = static_cast<int>(w.size());
  Observables& o = m.obs;
  for (const ClassifySample& s : w) {
    const Observables& x = s.obs;
    o.mean_speed += x.mean_speed, o.polarization += x.polarization;
    o.boid_tangential += x.boid_tangential, o.node_tangential += x.node_tangential;
    o.perimeter += x.perimeter, o.area += x.area;
    o.angular_momentum += x.angular_momentum, o.dispersion += x.dispersion;
    o.area_ratio += x.area_ratio, o.perimeter_ratio += x.perimeter_ratio;
    o.border_fraction += x.border_fraction;
    o.max_spring_strain = std::max(o.max_spring_strain, x.max_spring_strain);
    o.escaped = std::max(o.escaped, x.escaped);
    m.band_3_7 += band_sum(s.modes, 3, 7);
    m.band_10_20 += band_sum(s.modes, 10, 20);
  }
  const double n = static_cast<double>(w.size());
  for (double* v : {&o.mean_speed, &o.polarization, &o.boid_tangential, &o.node_tangential,
                    &o.perimeter, &o.area, &o.angular_momentum, &o.dispersion, &o.area_ratio,
                    &o.perimeter_ratio, &o.border_fraction, &m.band_3_7, &m.band_10_20})
    *v /= n;
  o.rotation = o.boid_tangential > 0 ? 1 : (o.boid_tangential < 0 ? -1 : 0);
  return m;
}

// The window-mean spectrum's dominant mode (m >= 2).
DominantMode mean_dominant(std::span<const ClassifySample> w) {
  if (w.empty()) return {};
  BoundaryModes mean = w.front().modes;
  std::fill(mean.amplitude.begin(), mean.amplitude.end(), 0.0);
  for (const ClassifySample& s : w)
    for (std::size_t m = 0; m < mean.amplitude.size() && m < s.modes.amplitude.size(); ++m)
      mean.amplitude[m] += s.modes.amplitude[m] / static_cast<double>(w.size());
  return dominant_mode(mean, 2);
}

GrowthFit band_growth(std::span<const ClassifySample> all, int lo, int hi) {
  std::vector<double> t, y;
  for (const ClassifySample& s : all) {
    const double b = band_sum(s.modes, lo, hi);
    if (b > 0) t.push_back(s.t), y.push_back(std::log(b));
  }
  return fit_growth(t, y);
}

}  // namespace

RunAnalysis analyze_run(const Params& p, std::span<const ClassifySample> samples) {
  RunAnalysis a;
  const auto w = window_of(samples, p.window);
  a.means = window_means(w);
  a.classification = classify(w, thresholds_from(p));
  a.dominant = mean_dominant(w);
  a.growth_3_7 = band_growth(samples, 3, 7);
  a.growth_10_20 = band_growth(samples, 10, 20);
  LinearTheory& th = a.theory;
  th.k_crit_R = theory::k_crit(p);
  th.lambda_crit_over_R = 2 * std::numbers::pi / th.k_crit_R;
  th.lambda_crit_eq27 = theory::lambda_crit_eq27(p);
  th.m_crit = th.k_crit_R;
  const double nan = std::nan("");
  th.delta_lag_3_7 =
      a.growth_3_7.growth ? theory::delta_lag_from_growth(p, a.growth_3_7.gamma) : nan;
  th.delta_lag_10_20 =
      a.growth_10_20.growth ? theory::delta_lag_from_growth(p, a.growth_10_20.gamma) : nan;
  return a;
}

}  // namespace boidloop
