#include "analysis/growth_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace boidloop {

namespace {

// Prefix sums of t, t^2, y, y^2 and t y, about reference values to keep the differences exact.
class Sums {
 public:
  Sums(const std::vector<double>& t, const std::vector<double>& y)
      : t_(t.size() + 1),
        tt_(t.size() + 1),
        y_(t.size() + 1),
        yy_(t.size() + 1),
        ty_(t.size() + 1) {
    const double t0 = 0.5 * (t.front() + t.back()), y0 = 0.5 * (y.front() + y.back());
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double a = t[k] - t0, b = y[k] - y0;
      t_[k + 1] = t_[k] + a, tt_[k + 1] = tt_[k] + a * a;
      y_[k + 1] = y_[k] + b, yy_[k + 1] = yy_[k] + b * b, ty_[k + 1] = ty_[k] + a * b;
    }
  }

  struct Line {
    double slope = 0, var_slope = 0, r2 = 0;
  };

  // The least-squares line through samples i..j inclusive (j - i >= 2).
  Line fit(int i, int j) const {
    const double n = j - i + 1;
    const double st = t_[j + 1] - t_[i], sy = y_[j + 1] - y_[i];
    const double sxx = tt_[j + 1] - tt_[i] - st * st / n;
    const double syy = yy_[j + 1] - yy_[i] - sy * sy / n;
    const double sxy = ty_[j + 1] - ty_[i] - st * sy / n;
    Line l;
    if (!(sxx > 0)) return l;
    l.slope = sxy / sxx;
    const double ssr = std::max(syy - l.slope * sxy, 0.0);
    l.r2 = syy > 0 ? 1 - ssr / syy : 0.0;
    l.var_slope = ssr / (n - 2) / sxx;
    return l;
  }

 private:
  std::vector<double> t_, tt_, y_, yy_, ty_;
};

// Means of consecutive blocks of `k` samples.
std::vector<double> block_means(std::span<const double> v, int k) {
  std::vector<double> out;
  for (std::size_t a = 0; a < v.size(); a += k) {
    const std::size_t b = std::min(v.size(), a + k);
    double sum = 0;
    for (std::size_t i = a; i < b; ++i) sum += v[i];
    out.push_back(sum / static_cast<double>(b - a));
  }
  return out;
}

// Running mean over 2h + 1 samples, fewer at the ends.
std::vector<double> running_mean(const std::vector<double>& v, int h) {
  const int n = static_cast<int>(v.size());
  std::vector<double> out(v.size());
  for (int i = 0; i < n; ++i) {
    const int a = std::max(0, i - h), b = std::min(n - 1, i + h);
    double sum = 0;
    for (int k = a; k <= b; ++k) sum += v[k];
    out[i] = sum / (b - a + 1);
  }
  return out;
}

// True when the slopes of the three thirds of samples i..j agree with `slope` within
// max(max_slope_change |slope|, z sigma_part).
bool steady(const Sums& sm, const Sums& raw, int i, int j, double slope,
            const GrowthFitOptions& opt) {
  const int n = j - i + 1;
  for (int part = 0; part < 3; ++part) {
    const int a = i + part * n / 3, b = i + (part + 1) * n / 3 - 1;
    const double sigma = std::sqrt(raw.fit(a, b).var_slope);
    const double allowed = std::max(opt.max_slope_change * std::fabs(slope), opt.z * sigma);
    if (std::fabs(sm.fit(a, b).slope - slope) > allowed) return false;
  }
  return true;
}

std::string text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string checked(std::span<const double> t, std::span<const double> y, double min_duration) {
  if (t.size() != y.size()) return "t and y differ in length";
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(y[i]))
      return "non-finite value at sample " + std::to_string(i);
    if (i > 0 && !(t[i] > t[i - 1])) return "t does not increase at sample " + std::to_string(i);
  }
  if (t.size() < 6 || t.back() - t.front() < min_duration)
    return "series shorter than the minimum window of " + text(min_duration) + " t_R";
  return {};
}

}  // namespace

GrowthFit fit_growth(std::span<const double> t_in, std::span<const double> y_in,
                     const GrowthFitOptions& opt) {
  GrowthFit g;
  g.reason = checked(t_in, y_in, opt.min_duration);
  if (!g.reason.empty()) return g;
  const int block = static_cast<int>((t_in.size() + opt.max_points - 1) / opt.max_points);
  const std::vector<double> t = block_means(t_in, block), y = block_means(y_in, block);
  const std::vector<double> smooth = running_mean(y, opt.smooth_half_width);
  const Sums raw(t, y), sm(t, smooth);
  const int n = static_cast<int>(t.size());

  int best_i = -1, best_j = -1;
  double best_r2 = 0;
  double largest_rise = -std::numeric_limits<double>::infinity();  // of windows with R^2 enough
  for (int i = 0; i < n; ++i) {
    int j = i + 8;
    while (j < n && t[j] - t[i] < opt.min_duration) ++j;
    for (; j < n; ++j) {
      const Sums::Line l = sm.fit(i, j);
      if (l.r2 < opt.min_r2) continue;
      const double rise = l.slope * (t[j] - t[i]);
      largest_rise = std::max(largest_rise, rise);
      if (rise < opt.min_rise || (best_i >= 0 && l.r2 <= best_r2)) continue;
      if (!steady(sm, raw, i, j, l.slope, opt)) continue;
      best_i = i, best_j = j, best_r2 = l.r2;
    }
  }
  if (best_i < 0) {
    g.reason = "no window of at least " + text(opt.min_duration) + " t_R rises steadily by " +
               text(opt.min_rise) + " e-folds with R^2 >= " + text(opt.min_r2);
    if (std::isfinite(largest_rise)) {
      g.reason += " (largest rise of a window with that R^2: " + text(largest_rise) + ")";
    } else {
      g.reason += " (no window reaches that R^2)";
    }
    return g;
  }
  const Sums::Line fit = raw.fit(best_i, best_j);
  g.growth = true;
  g.gamma = fit.slope;
  g.gamma_err = std::sqrt(fit.var_slope);
  g.t_start = t[best_i];
  g.t_end = t[best_j];
  g.rise = g.gamma * (g.t_end - g.t_start);
  g.r2 = best_r2;
  g.n_points = best_j - best_i + 1;
  return g;
}

}  // namespace boidloop
