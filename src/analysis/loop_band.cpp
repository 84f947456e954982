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
  const auto [xmin, xmax] = std::minmax_element(px.begin(), px.end());
  const auto [ymin, ymax] = std::minmax_element(py.begin(), py.end());
  x0_ = *xmin - band, y0_ = *ymin - band;
  const double w = *xmax + band - x0_, hgt = *ymax + band - y0_;
  double length = 0;
  for (int i = 0; i < n; ++i) {
    const int j = i + 1 == n ? 0 : i + 1;
    length += norm(px[j] - px[i], py[j] - py[i]);
  }
  // Cells 1.5 bands or a segment wide, at most 512 a side: wider cells hold more segments, narrower
  // ones make each segment cover more cells; 1.5 costs least at the defaults.
  const double h = std::max({1.5 * band, length / n, w / 512, hgt / 512});
  inv_h_ = 1 / h;
  cols_ = static_cast<int>(w * inv_h_) + 1, rows_ = static_cast<int>(hgt * inv_h_) + 1;
  // The cells each segment's box (grown by the band) covers, counted, then filled in cell order
  // with the segment's data, so that a query reads one contiguous run.
  std::vector<int> box(4 * static_cast<std::size_t>(n));
  first_.assign(static_cast<std::size_t>(cols_) * rows_ + 1, 0);
  for (int i = 0; i < n; ++i) {
    const int j = i + 1 == n ? 0 : i + 1;
    int* b = &box[4 * static_cast<std::size_t>(i)];
    b[0] = std::max(static_cast<int>((std::min(px[i], px[j]) - band - x0_) * inv_h_), 0);
    b[1] = std::min(static_cast<int>((std::max(px[i], px[j]) + band - x0_) * inv_h_), cols_ - 1);
    b[2] = std::max(static_cast<int>((std::min(py[i], py[j]) - band - y0_) * inv_h_), 0);
    b[3] = std::min(static_cast<int>((std::max(py[i], py[j]) + band - y0_) * inv_h_), rows_ - 1);
    for (int r = b[2]; r <= b[3]; ++r)
      for (int c = b[0]; c <= b[1]; ++c) ++first_[static_cast<std::size_t>(r) * cols_ + c + 1];
  }
  for (std::size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
  segments_.resize(static_cast<std::size_t>(first_.back()));
  std::vector<int> fill(first_.begin(), first_.end() - 1);
  for (int i = 0; i < n; ++i) {
    const int j = i + 1 == n ? 0 : i + 1;
    const double ex = px[j] - px[i], ey = py[j] - py[i], e2 = ex * ex + ey * ey;
    const Segment seg{px[i], py[i], ex, ey, e2 > 0 ? 1.0 / e2 : 0.0};
    const int* b = &box[4 * static_cast<std::size_t>(i)];
    for (int r = b[2]; r <= b[3]; ++r)
      for (int c = b[0]; c <= b[1]; ++c)
        segments_[fill[static_cast<std::size_t>(r) * cols_ + c]++] = seg;
  }
}

bool LoopBand::near(double x, double y) const {
  if (cols_ == 0) return false;
  const double fx = (x - x0_) * inv_h_, fy = (y - y0_) * inv_h_;
  if (!(fx >= 0 && fy >= 0 && fx < cols_ && fy < rows_)) return false;  // beyond the grown box
  const std::size_t cell = static_cast<std::size_t>(fy) * cols_ + static_cast<std::size_t>(fx);
  const double band2 = band_ * band_;
  for (int k = first_[cell]; k < first_[cell + 1]; ++k) {
    const Segment& g = segments_[k];
    if (segment_distance2(x, y, g.ax, g.ay, g.ex, g.ey, g.inv_e2) < band2) return true;
  }
  return false;
}

}  // namespace boidloop
