#include "analysis/run_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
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
    o.centroid_vx += x.centroid_vx, o.centroid_vy += x.centroid_vy, o.node_spin += x.node_spin;
    o.loop_crossed = std::max(o.loop_crossed, x.loop_crossed);
    m.band_3_7 += band_sum(s.modes, 3, 7);
    m.band_10_20 += band_sum(s.modes, 10, 20);
  }
  const double n = static_cast<double>(w.size());
  for (double* v : {&o.mean_speed, &o.polarization, &o.boid_tangential, &o.node_tangential,
                    &o.perimeter, &o.area, &o.angular_momentum, &o.dispersion, &o.area_ratio,
                    &o.perimeter_ratio, &o.border_fraction, &m.band_3_7, &m.band_10_20,
                    &o.centroid_vx, &o.centroid_vy, &o.node_spin})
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

// The first sample whose loop crossed or touched itself, or NaN.
double first_crossing(std::span<const ClassifySample> all) {
  for (const ClassifySample& s : all)
    if (s.obs.loop_crossed) return s.t;
  return std::nan("");
}

std::string crossing_reason(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "loop crossed itself at t = %.6g", t);
  return buf;
}

// The centroid's motion over the whole run; the MSD takes the samples as evenly spaced (they are
// every sample_every steps, or every trajectory frame), at their mean spacing.
Locomotion locomotion_of(std::span<const ClassifySample> all) {
  Locomotion l;
  if (all.empty()) return l;
  std::vector<double> x, y;
  for (const ClassifySample& s : all) {
    l.mean_centroid_speed +=
        std::sqrt(s.obs.centroid_vx * s.obs.centroid_vx + s.obs.centroid_vy * s.obs.centroid_vy);
    l.rotation_rate += s.obs.node_spin;
    x.push_back(s.modes.cx), y.push_back(s.modes.cy);
  }
  const double n = static_cast<double>(all.size());
  l.mean_centroid_speed /= n, l.rotation_rate /= n;
  l.displacement_x = x.back() - x.front(), l.displacement_y = y.back() - y.front();
  l.net_displacement =
      std::sqrt(l.displacement_x * l.displacement_x + l.displacement_y * l.displacement_y);
  if (all.size() >= 2) {
    const double spacing = (all.back().t - all.front().t) / (n - 1);
    l.msd = mean_squared_displacement(x, y, spacing);
  }
  l.fit = fit_persistent_walk(l.msd);
  return l;
}

}  // namespace

RunAnalysis analyze_run(const Params& p, std::span<const ClassifySample> samples) {
  RunAnalysis a;
  const auto w = window_of(samples, p.window);
  a.means = window_means(w);
  a.classification = classify(w, thresholds_from(p));
  a.loop_crossed_at = first_crossing(samples);
  if (std::isfinite(a.loop_crossed_at))  // no shape of a boundary that has passed through itself
    unclassify_boundary(a.classification, crossing_reason(a.loop_crossed_at));
  a.locomotion = locomotion_of(samples);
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
