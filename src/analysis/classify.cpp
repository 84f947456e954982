#include "analysis/classify.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace boidloop {

ClassifySample make_sample(const State& s, double t, int m_max, const ObserveOptions& opt) {
  return {s.step, t, observe(s, opt), boundary_modes(s, m_max)};
}

ClassifyThresholds thresholds_from(const Params& p) {
  ClassifyThresholds th;
  th.gas_polarization = p.gas_polarization;
  th.bullet_dispersion = p.bullet_dispersion;
  th.bullet_polarization = p.bullet_polarization;
  th.sloshing_polarization = p.sloshing_polarization;
  th.circulating_tangential = p.circulating_tangential;
  th.circulating_border = p.circulating_border;
  th.circle_max = p.circle_max;
  th.sprocket_min = p.sprocket_min;
  th.sprocket_dominance = p.sprocket_dominance;
  th.rotating_tangential = p.rotating_tangential;
  return th;
}

std::span<const ClassifySample> window_of(std::span<const ClassifySample> samples,
                                          double t_window) {
  if (samples.empty()) return samples;
  const double t_last = samples.back().t;
  const double from = t_last - t_window - 1e-9 * std::max(1.0, std::fabs(t_last));
  std::size_t first = samples.size() - 1;
  while (first > 0 && samples[first - 1].t >= from) --first;
  return samples.subspan(first);
}

namespace {

std::string text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

void add_reason(std::string& reason, std::string_view why) {
  if (!reason.empty()) reason += "; ";
  reason += why;
}

// The flock labels whose rules the window means of `c` fit, in the order of kFlockLabels.
std::vector<std::string> flock_matches(const Classification& c, const ClassifyThresholds& th) {
  const double turn = std::fabs(c.boid_tangential);
  const bool turning = turn > th.circulating_tangential;
  const bool at_loop = c.border_fraction > th.circulating_border;
  const bool jammed = c.dispersion < th.bullet_dispersion;
  std::vector<std::string> fits;
  if (c.polarization < th.gas_polarization && !(turning && at_loop)) fits.emplace_back("gas");
  if (turning && at_loop && turn > c.polarization) fits.emplace_back("circulating");
  if (jammed && c.polarization > th.bullet_polarization) fits.emplace_back("bullet");
  if (!jammed && c.polarization > th.sloshing_polarization && c.polarization >= turn)
    fits.emplace_back("sloshing");
  return fits;
}

// The numbers every flock rule reads, with the thresholds they are compared with.
std::string flock_numbers(const Classification& c, const ClassifyThresholds& th) {
  const std::pair<const char*, double> parts[] = {
      {"polarization ", c.polarization},
      {" (gas < ", th.gas_polarization},
      {", bullet > ", th.bullet_polarization},
      {", sloshing > ", th.sloshing_polarization},
      {"), dispersion ", c.dispersion},
      {" (bullet < ", th.bullet_dispersion},
      {"), |boid_tangential| ", std::fabs(c.boid_tangential)},
      {" (circulating > ", th.circulating_tangential},
      {" and > polarization), border_fraction ", c.border_fraction},
      {" (circulating > ", th.circulating_border}};
  std::string s;
  for (const auto& [words, value] : parts) {
    s += words;
    s += text(value);
  }
  s += ")";
  return s;
}

// Window means of the observables and of the relative spectrum A_m / A_0, m = 2..m_max; false
// when some number is not finite.
bool take_means(std::span<const ClassifySample> w, Classification& c, std::vector<double>& a) {
  int m_max = w.front().modes.m_max();
  for (const ClassifySample& s : w) m_max = std::min(m_max, s.modes.m_max());
  a.assign(static_cast<std::size_t>(std::max(m_max + 1, 0)), 0.0);
  bool finite = true;
  for (const ClassifySample& s : w) {
    const Observables& o = s.obs;
    c.polarization += o.polarization, c.dispersion += o.dispersion;
    c.boid_tangential += o.boid_tangential, c.angular_momentum += o.angular_momentum;
    c.node_tangential += o.node_tangential, c.border_fraction += o.border_fraction;
    c.max_escaped = std::max(c.max_escaped, o.escaped);
    const double a0 = s.modes.amplitude.empty() ? 0.0 : s.modes.amplitude[0];
    for (int m = 2; m <= m_max; ++m) a[m] += s.modes.amplitude[m] / a0;
  }
  const double n = static_cast<double>(w.size());
  for (double* v : {&c.polarization, &c.dispersion, &c.boid_tangential, &c.angular_momentum,
                    &c.node_tangential, &c.border_fraction}) {
    *v /= n;
    finite = finite && std::isfinite(*v);
  }
  for (double& v : a) {
    v /= n;
    finite = finite && std::isfinite(v);
  }
  return finite;
}

// The largest and second largest a_m, m >= 2.
void find_peaks(Classification& c, const std::vector<double>& a) {
  for (int m = 2; m < static_cast<int>(a.size()); ++m) {
    if (a[m] > c.dominant_relative) {
      c.second_relative = c.dominant_relative;
      c.dominant_relative = a[m], c.dominant_m = m;
    } else if (a[m] > c.second_relative) {
      c.second_relative = a[m];
    }
  }
}

void label_boundary(Classification& c, const ClassifyThresholds& th) {
  if (c.dominant_relative < th.circle_max) {
    c.boundary = "circle";
  } else if (c.dominant_m == 2) {
    c.boundary = "oval";
  } else if (c.dominant_relative >= th.sprocket_min &&
             c.dominant_relative >= th.sprocket_dominance * c.second_relative) {
    c.boundary = "sprocket";
    c.sprocket_m = c.dominant_m;
  } else {
    c.boundary = "irregular";
  }
  c.boundary_rotating = std::fabs(c.node_tangential) > th.rotating_tangential;
}

}  // namespace

void label_flock(Classification& c, const ClassifyThresholds& th) {
  const std::vector<std::string> fits = flock_matches(c, th);
  if (fits.size() == 1) {
    c.flock = fits.front();
    return;
  }
  c.flock = "unclassified";
  std::string why = fits.empty() ? "no flock rule fits" : "several flock rules fit (";
  for (std::size_t i = 0; i < fits.size(); ++i) {
    why += fits[i];
    why += i + 1 < fits.size() ? " and " : ")";
  }
  why += ": ";
  why += flock_numbers(c, th);
  add_reason(c.reason, why);
}

void mark_unclassified(Classification& c, std::string_view why) {
  c.flock = c.boundary = "unclassified";
  c.sprocket_m = 0;
  add_reason(c.reason, why);
}

Classification classify(std::span<const ClassifySample> window, const ClassifyThresholds& th) {
  Classification c;
  c.thresholds = th;
  c.flock = c.boundary = "unclassified";
  c.n_samples = static_cast<int>(window.size());
  if (window.empty()) {
    c.reason = "no samples";
    return c;
  }
  c.t_start = window.front().t;
  c.t_end = window.back().t;
  std::vector<double> a;
  if (!take_means(window, c, a)) add_reason(c.reason, "non-finite values in the window");
  find_peaks(c, a);
  if (c.max_escaped > 0)
    add_reason(c.reason,
               "boids escaped the loop (up to " + std::to_string(c.max_escaped) + " in a sample)");
  if (c.n_samples < th.min_samples)
    add_reason(c.reason, std::to_string(c.n_samples) + " samples, fewer than " +
                             std::to_string(th.min_samples));
  if (c.t_end - c.t_start < th.min_duration)
    add_reason(c.reason, "window of " + text(c.t_end - c.t_start) + " t_R, shorter than " +
                             text(th.min_duration) + " t_R");
  if (!c.reason.empty()) return c;
  label_flock(c, th);
  label_boundary(c, th);
  return c;
}

void unclassify_boundary(Classification& c, const std::string& why) {
  c.boundary = "unclassified";
  c.sprocket_m = 0;
  add_reason(c.reason, why);
}

}  // namespace boidloop
