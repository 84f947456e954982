#include "analysis/loop_band.hpp"
#include "analysis/norm.hpp"

#include <algorithm>
#include <cmath>

namespace boidloop {

namespace {
double segment_distance2(double x, double y, double ax, double ay, double bx, double by) {
  const double ex = bx - ax, ey = by - ay;
  const double e2 = ex * ex + ey * ey;
  const double t = e2 > 0 ? std::clamp(((x - ax) * ex + (y - ay) * ey) / e2, 0.0, 1.0) : 0.0;
  const double dx = x - (ax + t * ex), dy = y - (ay + t * ey);
  return dx * dx + dy * dy;
}
}  // namespace

LoopBand::LoopBand(const State& s, double band)
    : px_(s.nx), py_(s.ny), band_(band), x0_(0), y0_(0), inv_h_(1) {
  const int n = s.n_nodes();
  if (n == 0 || !(band > 0)) return;
  const auto [xmin, xmax] = std::minmax_element(px_.begin(), px_.end());
  const auto [ymin, ymax] = std::minmax_element(py_.begin(), py_.end());
  x0_ = *xmin - band, y0_ = *ymin - band;
  const double w = *xmax + band - x0_, hgt = *ymax + band - y0_;
  double length = 0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    length += norm(px_[j] - px_[i], py_[j] - py_[i]);
  }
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
      const int c0 = static_cast<int>((std::min(px_[i], px_[j]) - band - x0_) * inv_h_);
      const int c1 = static_cast<int>((std::max(px_[i], px_[j]) + band - x0_) * inv_h_);
      const int r0 = static_cast<int>((std::min(py_[i], py_[j]) - band - y0_) * inv_h_);
      const int r1 = static_cast<int>((std::max(py_[i], py_[j]) + band - y0_) * inv_h_);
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
  const int n = static_cast<int>(px_.size());
  for (int k = first_[cell]; k < first_[cell + 1]; ++k) {
    const int i = segments_[k], j = (i + 1) % n;
    if (segment_distance2(x, y, px_[i], py_[i], px_[j], py_[j]) < band_ * band_) return true;
  }
  return false;
}

}  // namespace boidloop
