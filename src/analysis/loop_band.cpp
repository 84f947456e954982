#include "analysis/loop_band.hpp"
#include "analysis/norm.hpp"

#include <algorithm>
#include <cmath>

namespace boidloop {

namespace {
// Squared distance from (x, y) to the segment a + t e, 0 <= t <= 1.
inline double segment_distance2(double x, double y, double ax, double ay, double ex, double ey,
                                double inv_e2) {
  const double t = std::clamp(((x - ax) * ex + (y - ay) * ey) * inv_e2, 0.0, 1.0);
  const double dx = x - (ax + t * ex), dy = y - (ay + t * ey);
  return dx * dx + dy * dy;
}
}  // namespace

LoopBand::LoopBand(const State& s, double band) : band_(band), x0_(0), y0_(0), inv_h_(1) {
  const int n = s.n_nodes();
  if (n == 0 || !(band > 0)) return;
  const std::vector<double>& px = s.nx;
  const std::vector<double>& py = s.ny;
  ax_ = px, ay_ = py;
  ex_.resize(n), ey_.resize(n), inv_e2_.resize(n);
  for (int i = 0; i < n; ++i) {
    const int j = i + 1 == n ? 0 : i + 1;
    ex_[i] = px[j] - px[i], ey_[i] = py[j] - py[i];
    const double e2 = ex_[i] * ex_[i] + ey_[i] * ey_[i];
    inv_e2_[i] = e2 > 0 ? 1.0 / e2 : 0.0;
  }
  const auto [xmin, xmax] = std::minmax_element(px.begin(), px.end());
  const auto [ymin, ymax] = std::minmax_element(py.begin(), py.end());
  x0_ = *xmin - band, y0_ = *ymin - band;
  const double w = *xmax + band - x0_, hgt = *ymax + band - y0_;
  double length = 0;
  for (int i = 0; i < n; ++i) length += norm(ex_[i], ey_[i]);
  // Cells about a band or a segment wide, at most 512 a side.
  const double h = std::max({band, length / n, w / 512, hgt / 512});
  inv_h_ = 1 / h;
  cols_ = static_cast<int>(w * inv_h_) + 1, rows_ = static_cast<int>(hgt * inv_h_) + 1;
  first_.assign(static_cast<std::size_t>(cols_) * rows_ + 1, 0);
  // Two passes over the cells each segment's box (grown by the band) covers: count, then fill.
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill(first_.begin(), first_.end() - 1);
    if (pass == 1) segments_.resize(static_cast<std::size_t>(first_.back()));
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      const int c0 = static_cast<int>((std::min(px[i], px[j]) - band - x0_) * inv_h_);
      const int c1 = static_cast<int>((std::max(px[i], px[j]) + band - x0_) * inv_h_);
      const int r0 = static_cast<int>((std::min(py[i], py[j]) - band - y0_) * inv_h_);
      const int r1 = static_cast<int>((std::max(py[i], py[j]) + band - y0_) * inv_h_);
      for (int r = std::max(r0, 0); r <= std::min(r1, rows_ - 1); ++r)
        for (int c = std::max(c0, 0); c <= std::min(c1, cols_ - 1); ++c) {
          const std::size_t cell = static_cast<std::size_t>(r) * cols_ + c;
          if (pass == 0)
            ++first_[cell + 1];
          else
            segments_[fill[cell]++] = i;
        }
    }
    if (pass == 0)
      for (std::size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
  }
}

bool LoopBand::near(double x, double y) const {
  if (cols_ == 0) return false;
  const double fx = (x - x0_) * inv_h_, fy = (y - y0_) * inv_h_;
  if (!(fx >= 0 && fy >= 0 && fx < cols_ && fy < rows_)) return false;  // beyond the grown box
  const std::size_t cell = static_cast<std::size_t>(fy) * cols_ + static_cast<std::size_t>(fx);
  const double band2 = band_ * band_;
  for (int k = first_[cell]; k < first_[cell + 1]; ++k) {
    const int i = segments_[k];
    if (segment_distance2(x, y, ax_[i], ay_[i], ex_[i], ey_[i], inv_e2_[i]) < band2) return true;
  }
  return false;
}

}  // namespace boidloop
