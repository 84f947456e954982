#include "core/pair_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#ifdef __AVX2__
#include <immintrin.h>
#endif

namespace boidloop {

namespace {

// Makes room for `more` pairs beyond out.n, and for the 4-wide stores of scan() past the end.
inline void reserve_more(PairList& out, int more) {
  const std::size_t need = static_cast<std::size_t>(out.n) + static_cast<std::size_t>(more) + 4;
  if (need <= out.b.size()) return;
  const std::size_t cap = std::max(need, 2 * out.b.size());
  out.b.resize(cap), out.r2.resize(cap);
}

#ifdef __AVX2__
// For each 4-bit mask of kept lanes, the permutation that moves the kept lanes to the front in
// order: as 32-bit halves of the four doubles (for _mm256_permutevar8x32_ps) and as lane numbers.
struct CompressTables {
  alignas(32) int halves[16][8] = {};
  alignas(16) int lanes[16][4] = {};
  constexpr CompressTables() {
    for (int mask = 0; mask < 16; ++mask)
      for (int lane = 0, slot = 0; lane < 4; ++lane)
        if (mask & (1 << lane)) {
          halves[mask][2 * slot] = 2 * lane, halves[mask][2 * slot + 1] = 2 * lane + 1;
          lanes[mask][slot++] = lane;
        }
  }
};
inline constexpr CompressTables kCompress{};
#endif

// Tests candidates b in [lo, hi) against the particle at (xa, ya), appending the close ones
// without a branch: each is written, and kept by advancing n only when it is close (mispredicted
// branches cost more than the stores). With AVX2, four candidates at a time: the same r2, the
// same pairs in the same order, compressed to the front by a table of permutations.
inline void scan(PairList& out, double xa, double ya, int lo, int hi, const double* x,
                 const double* y, double cut2) {
  int n = out.n;
  int* b = out.b.data();
  double* r2s = out.r2.data();
#ifdef __AVX2__
  const __m256d vxa = _mm256_set1_pd(xa), vya = _mm256_set1_pd(ya);
  const __m256d vcut2 = _mm256_set1_pd(cut2), zero = _mm256_setzero_pd();
  for (int j = lo; j < hi; j += 4) {
    // Lanes past hi read the grid's padding (kScanPadding) and are masked off.
    const __m256d dx = _mm256_sub_pd(vxa, _mm256_loadu_pd(x + j));
    const __m256d dy = _mm256_sub_pd(vya, _mm256_loadu_pd(y + j));
    const __m256d r2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
    const __m256d keep =
        _mm256_and_pd(_mm256_cmp_pd(r2, vcut2, _CMP_LT_OQ), _mm256_cmp_pd(r2, zero, _CMP_GT_OQ));
    const int mask = _mm256_movemask_pd(keep) & ((1 << std::min(hi - j, 4)) - 1);
    const __m256i halves =
        _mm256_load_si256(reinterpret_cast<const __m256i*>(kCompress.halves[mask]));
    const __m128i lanes = _mm_load_si128(reinterpret_cast<const __m128i*>(kCompress.lanes[mask]));
    _mm256_storeu_pd(r2s + n,
                     _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(r2), halves)));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(b + n), _mm_add_epi32(_mm_set1_epi32(j), lanes));
    n += __builtin_popcount(static_cast<unsigned>(mask));
  }
#else
  for (int j = lo; j < hi; ++j) {
    const double dx = xa - x[j], dy = ya - y[j];
    const double r2 = dx * dx + dy * dy;
    b[n] = j, r2s[n] = r2;
    n += (r2 < cut2) & (r2 > 0);
  }
#endif
  out.n = n;
}

constexpr int kMaxReach = 8;

// The boids of rows [row_a, row_b) in the columns within `reach` of cx, one contiguous range a
// row (cells of a row are consecutive): lo[r], hi[r] for row row_a + r. Returns their count.
int rows_about(const GridGeometry& geo, const int* start, int cx, int row_a, int row_b, int reach,
               int* lo, int* hi) {
  const int x0 = std::max(cx - reach, 0), x1 = std::min(cx + reach, geo.nx - 1);
  int count = 0;
  for (int row = row_a, r = 0; row < row_b; ++row, ++r) {
    lo[r] = start[row * geo.nx + x0], hi[r] = start[row * geo.nx + x1 + 1];
    count += hi[r] - lo[r];
  }
  return count;
}

}  // namespace

void find_boid_pairs(const NeighbourGrid& g, double cut2, int row_lo, int row_hi, PairList& out) {
  const GridGeometry& geo = g.geometry;
  const int* start = g.boids.start.data();
  const int a0 = start[row_lo * geo.nx], a1 = start[row_hi * geo.nx];
  out.n = 0;
  out.a0 = a0;
  out.first.resize(static_cast<std::size_t>(a1 - a0) + 1);
  const int reach = std::min(geo.reach, kMaxReach);
  const double* x = g.bx.data();
  const double* y = g.by.data();
  for (int cy = row_lo; cy < row_hi; ++cy) {
    for (int cx = 0; cx < geo.nx; ++cx) {
      const int c = cy * geo.nx + cx;
      if (start[c] == start[c + 1]) continue;  // many cells are empty when boids crowd the wall
      // Half the stencil: this row from the cell itself to `reach` cells east, then the `reach`
      // rows above from `reach` cells west to `reach` east; each a contiguous range of boids.
      const int east_hi = start[cy * geo.nx + std::min(cx + reach, geo.nx - 1) + 1];
      // The rows north, found once per cell; room for every candidate of the cell at once.
      const int rows = std::min(cy + reach, geo.ny - 1) - cy;
      int lo[kMaxReach], hi[kMaxReach];
      const int north = rows_about(geo, start, cx, cy + 1, cy + 1 + rows, reach, lo, hi);
      reserve_more(out, (start[c + 1] - start[c]) * (east_hi - start[c] + north));
      for (int i = start[c]; i < start[c + 1]; ++i) {
        out.first[i - a0] = out.n;
        scan(out, x[i], y[i], i + 1, east_hi, x, y, cut2);
        for (int r = 0; r < rows; ++r) scan(out, x[i], y[i], lo[r], hi[r], x, y, cut2);
      }
    }
  }
  out.first[a1 - a0] = out.n;
}

void find_boid_pairs_from_below(const NeighbourGrid& g, double cut2, int row_lo, int row_hi,
                                PairList& out) {
  const GridGeometry& geo = g.geometry;
  const int* start = g.boids.start.data();
  const int reach = std::min(geo.reach, kMaxReach);
  const int top = std::min(row_lo + reach, row_hi);
  const int a0 = start[row_lo * geo.nx], a1 = start[top * geo.nx];
  out.n = 0;
  out.a0 = a0;
  out.first.resize(static_cast<std::size_t>(a1 - a0) + 1);
  const double* x = g.bx.data();
  const double* y = g.by.data();
  for (int cy = row_lo; cy < top; ++cy) {
    // The rows below the block that reach this row, upwards: the mirror of the north rows above.
    const int bottom = std::max(cy - reach, 0), rows = row_lo - bottom;
    for (int cx = 0; cx < geo.nx; ++cx) {
      const int c = cy * geo.nx + cx;
      if (start[c] == start[c + 1]) continue;
      int lo[kMaxReach], hi[kMaxReach];
      const int south = rows_about(geo, start, cx, bottom, row_lo, reach, lo, hi);
      reserve_more(out, (start[c + 1] - start[c]) * south);
      for (int b = start[c]; b < start[c + 1]; ++b) {
        out.first[b - a0] = out.n;
        // x_b - x_i is -(x_i - x_b) exactly, so r^2 has the bits the search below measured.
        for (int r = 0; r < rows; ++r) scan(out, x[b], y[b], lo[r], hi[r], x, y, cut2);
      }
    }
  }
  out.first[a1 - a0] = out.n;
}

void find_node_boid_pairs(const NeighbourGrid& g, double cut2, PairList& out) {
  out.n = 0;
  out.a0 = 0;
  const GridGeometry& geo = g.geometry;
  const GridGeometry& fine = g.fine;
  const int* start = g.boids.start.data();
  const double* x = g.bx.data();
  const double* y = g.by.data();
  const int n_nodes = static_cast<int>(g.nodes.index.size());
  out.first.resize(static_cast<std::size_t>(n_nodes) + 1);
  const double cut = std::sqrt(cut2);
  std::vector<std::int64_t>& keys = out.sort_keys;
  for (int k = 0; k < n_nodes; ++k) {
    const int first = out.first[k] = out.n;
    // The cells that the square of side 2 cut about the node touches: one or two a side, as the
    // cutoff is smaller than a cell at Table I. (A boid within the cutoff lies in the square, and
    // the cell of a coordinate never decreases as the coordinate grows.)
    const int x0 = geo.cx(g.nx[k] - cut), x1 = geo.cx(g.nx[k] + cut);
    const int y0 = geo.cy(g.ny[k] - cut), y1 = geo.cy(g.ny[k] + cut);
    for (int ny = y0; ny <= y1; ++ny) {
      // Cells x0..x1 of one row are consecutive, so their boids are one contiguous range.
      const int lo = start[ny * geo.nx + x0], hi = start[ny * geo.nx + x1 + 1];
      reserve_more(out, hi - lo);
      scan(out, g.nx[k], g.ny[k], lo, hi, x, y, cut2);
    }
    // The node's boids in the order of the fine grid (by fine cell, then by id), which fixes
    // the order in which each boid adds its nodes' forces, whatever grid found them.
    const int found = out.n - first;
    if (found < 2) continue;
    keys.resize(static_cast<std::size_t>(found));
    const std::int64_t n_boids = g.n_boids();
    for (int p = 0; p < found; ++p) {
      const int b = out.b[first + p];
      const std::int64_t fine_cell = fine.cy(y[b]) * fine.nx + fine.cx(x[b]);
      keys[p] = (fine_cell * n_boids + g.ids[b]) * found + p;
    }
    std::sort(keys.begin(), keys.end());
    out.scratch_b.assign(out.b.begin() + first, out.b.begin() + out.n);
    out.scratch_r2.assign(out.r2.begin() + first, out.r2.begin() + out.n);
    for (int p = 0; p < found; ++p) {
      const int from = static_cast<int>(keys[p] % found);
      out.b[first + p] = out.scratch_b[from], out.r2[first + p] = out.scratch_r2[from];
    }
  }
  out.first[n_nodes] = out.n;
}

}  // namespace boidloop
