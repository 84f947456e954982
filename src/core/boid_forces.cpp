#include "core/boid_forces.hpp"
#include "core/force_laws.hpp"
#include "core/parallel.hpp"
#include "core/row_blocks.hpp"

#include <algorithm>
#include <cstring>

namespace boidloop {

namespace {

// Eq. (4) for pairs [lo, hi): force / r, zero beyond 2 d_repel (those pairs only align). No
// branch, so the loop vectorises; r is clamped where the pair is masked anyway. kAllNear: every
// listed pair repels (d_align <= 2 d_repel, as at Table I), so there is nothing to mask; the bits
// are the same either way.
template <bool kAllNear>
void repel_range(const RepelLaw& law_in, const double* __restrict r2, double* __restrict k, int lo,
                 int hi) {
  const RepelLaw law = law_in;  // a local copy: the stores to k cannot alias it
  for (int p = lo; p < hi; ++p) {
    if constexpr (kAllNear) {
      k[p] = law.over_r(std::sqrt(r2[p]));
    } else {
      const bool near = r2[p] < law.cut2;
      const double v = law.over_r(std::sqrt(near ? r2[p] : law.cut2));
      k[p] = near ? v : 0.0;
    }
  }
}

// The same with pair_precision = mixed: Eq. (4) in single precision from the pair's double r^2,
// k back in double. One pair (the tail of repel_range_single) ...
template <bool kAllNear>
double repel_single(const RepelLaw& law, const RepelLawSingle& single, double r2) {
  const double k = single.over_r(std::sqrt(RepelLawSingle::r2_of(r2)));
  return kAllNear || r2 < law.cut2 ? k : 0.0;
}

// ... and eight at a time, lane by lane the same operations: a pair's k does not depend on where
// it falls in the list.
template <bool kAllNear>
void repel_range_single(const RepelLaw& law, const RepelLawSingle& single,
                        const double* __restrict r2, double* __restrict k, int lo, int hi) {
  int p = lo;
  for (; p + 8 <= hi; p += 8) {
    v4d a, b;
    std::memcpy(&a, r2 + p, sizeof a), std::memcpy(&b, r2 + p + 4, sizeof b);
    const v8f x = at_least(concat(__builtin_convertvector(a, v4f), __builtin_convertvector(b, v4f)),
                           1e-30f);  // RepelLawSingle::r2_of
    const v8f kf = single.over_r(sqrt8(x));
    v4d ka = low_to_double(kf), kb = high_to_double(kf);
    if constexpr (!kAllNear) ka = keep_where(a < law.cut2, ka), kb = keep_where(b < law.cut2, kb);
    std::memcpy(k + p, &ka, sizeof ka), std::memcpy(k + p + 4, &kb, sizeof kb);
  }
  for (; p < hi; ++p) k[p] = repel_single<kAllNear>(law, single, r2[p]);
}

// The kernel over a whole list, in chunks of 4096 pairs shared among threads (each pair's k is
// its own: the same bits for any count).
template <bool kAllNear, bool kSingle>
void repel_kernel(const RepelLaw& law, const RepelLawSingle& single, PairList& pairs, int threads) {
  const int n = pairs.size();
  pairs.k.resize(static_cast<std::size_t>(n));
  const auto range = [&](int lo, int hi) {
    if constexpr (kSingle)
      repel_range_single<kAllNear>(law, single, pairs.r2.data(), pairs.k.data(), lo, hi);
    else
      repel_range<kAllNear>(law, pairs.r2.data(), pairs.k.data(), lo, hi);
  };
  if (!go_parallel(threads, n)) return range(0, n);
  constexpr int chunk = 4096;
  const int n_chunks = (n + chunk - 1) / chunk;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int c = 0; c < n_chunks; ++c) range(c * chunk, std::min((c + 1) * chunk, n));
}

// What a pass over a pair list reads: the boids' positions and velocities in cell order, and the
// list's groups, partners, forces / r and r^2; n_first groups.
struct PairArrays {
  const v2d* pos;
  const v2d* vel;
  const int* first;
  const int* partner;
  const double* k;
  const double* r2;
  int n_first;
};
PairArrays arrays_of(const NeighbourGrid& g, const PairList& pairs) {
  return {g.bp.data(),
          g.bv.data(),
          pairs.first.data(),
          pairs.b.data(),
          pairs.k.data(),
          pairs.r2.data(),
          static_cast<int>(pairs.first.size()) - 1};
}

// The weight of v_j in w_i, Eq. (7): +1, or in nematic mode -1 where v_i . v_j < 0. Symmetric in
// i and j bit for bit (a product commutes exactly), so both sides of a pair agree.
template <bool kNematic>
inline double align_sign(v2d vi, v2d vj) {
  if constexpr (kNematic)
    return vi[0] * vj[0] + vi[1] * vj[1] < 0 ? -1.0 : 1.0;
  else
    return 1.0;
}

// Newton's third law pair by pair. Pairs come grouped by their first boid i, whose sums stay in
// registers; the partner j receives its share at once, unless it lies beyond j_end, in the next
// block, which gathers that share itself (add_from_below). Every boid thus receives its
// contributions in pair order, the same for any thread count. The four sums (fx, fy, wx, wy) of a
// boid travel as one vector, lane by lane the same operations as four scalars. kAllAlign: every
// listed pair aligns (d_align >= 2 d_repel, as at Table I); the bits are the same either way.
// kLast: the last block, whose partners all lie within it. kNematic: align_mode = nematic (the
// polar path keeps its operations: no sign is computed there).
template <bool kAllAlign, bool kNematic, bool kLast>
void accumulate(const NeighbourGrid& g, const PairList& pairs, double align2, int j_end,
                BoidSums* sums, unsigned char* __restrict aligns) {
  const auto [pos, vel, first, partner, k, r2, n_first] = arrays_of(g, pairs);
  for (int l = 0; l < n_first; ++l) {
    const int i = pairs.a0 + l;
    v2d own_f{0, 0}, own_w{0, 0};
    unsigned char own_aligns = 0;
    const v2d pi = pos[i], vi = vel[i];
    const int lo = first[l], hi = first[l + 1];
    for (int p = lo; p < hi; ++p) {
      const int j = partner[p];
      // The same subtraction as in find_boid_pairs, so the same bits as the r2 it measured.
      const v2d f = k[p] * (pi - pos[j]);
      own_f += f;
      if constexpr (kAllAlign && kNematic) {
        const double sign = align_sign<true>(vi, vel[j]);
        own_w += sign * vel[j];
        if (kLast || j < j_end) {
          sums[j].fw += concat(-f, sign * vi);
          aligns[j] = 1;
        }
      } else if constexpr (kAllAlign) {
        own_w += vel[j];
        if (kLast || j < j_end) {
          sums[j].fw += concat(-f, vi);  // a - b is a + (-b), bit for bit
          aligns[j] = 1;
        }
      } else {
        // Eq. (7): j != i and 0 < r < d_align. A 0/1 weight keeps the loop free of branches.
        const bool aligned = r2[p] < align2;
        const double w = aligned ? align_sign<kNematic>(vi, vel[j]) : 0.0;
        own_w += w * vel[j];
        own_aligns |= aligned;
        if (kLast || j < j_end) {
          sums[j].fw += concat(-f, w * vi);
          aligns[j] |= aligned;
        }
      }
    }
    sums[i].fw += concat(own_f, own_w);
    if constexpr (kAllAlign) own_aligns = hi > lo;
    aligns[i] |= own_aligns;
  }
}

// The shares that the boids of the block's first `reach` rows receive from pairs whose first boid
// lies in the rows below the block: what accumulate() would have added, from the same pairs found
// again from this side (find_boid_pairs_from_below) with the same r^2 and force, and in the same
// order of addition (rows upwards, boids in cell order), before the block's own pairs add theirs.
template <bool kAllAlign, bool kNematic>
void add_from_below(const NeighbourGrid& g, const PairList& pairs, double align2, BoidSums* sums,
                    unsigned char* __restrict aligns) {
  const auto [pos, vel, first, partner, k, r2, n_first] = arrays_of(g, pairs);
  for (int l = 0; l < n_first; ++l) {
    const int j = pairs.a0 + l;
    v4d in = sums[j].fw;
    unsigned char in_aligns = aligns[j];
    const v2d pj = pos[j], pj_v = vel[j];
    for (int p = first[l]; p < first[l + 1]; ++p) {
      const int i = partner[p];
      const v2d f = k[p] * (pos[i] - pj);  // as accumulate() computes it from i's side
      if constexpr (kAllAlign && kNematic) {
        in += concat(-f, align_sign<true>(vel[i], pj_v) * vel[i]);
        in_aligns = 1;
      } else if constexpr (kAllAlign) {
        in += concat(-f, vel[i]);
        in_aligns = 1;
      } else {
        const bool aligned = r2[p] < align2;
        in += concat(-f, (aligned ? align_sign<kNematic>(vel[i], pj_v) : 0.0) * vel[i]);
        in_aligns |= aligned;
      }
    }
    sums[j].fw = in, aligns[j] = in_aligns;
  }
}

// Boids whose pairs are listed at once: their list (about 10 pairs a boid at Table I's density,
// 20 bytes a pair) then fits the second-level cache with room to spare.
constexpr int kChunkBoids = 2048;

// Everything the boids of rows [row_lo, row_hi) receive from boid-boid pairs. kSingle:
// pair_precision = mixed.
template <bool kAllNear, bool kAllAlign, bool kSingle, bool kNematic>
void block_forces(const NeighbourGrid& g, const RepelLaw& law, const RepelLawSingle& single,
                  double cut2, double align2, int row_lo, int row_hi, int kernel_threads,
                  PairList& pairs, PairList& from_below, BoidSums* sums, unsigned char* aligns) {
  const int j_begin = g.boids.start[row_lo * g.geometry.nx];
  const int j_end = g.boids.start[row_hi * g.geometry.nx];
  std::fill(sums + j_begin, sums + j_end, BoidSums{v4d{0, 0, 0, 0}});  // only this block's
  std::fill(aligns + j_begin, aligns + j_end, 0);
  if (row_lo > 0) {
    find_boid_pairs_from_below(g, cut2, row_lo, row_hi, from_below);
    repel_kernel<kAllNear, kSingle>(law, single, from_below, kernel_threads);
    add_from_below<kAllAlign, kNematic>(g, from_below, align2, sums, aligns);
  }
  // The block's own pairs a few rows at a time, so that the list stays in the second-level cache:
  // its first boids come in the same order as in one pass, and so does every boid's sum.
  const int nx = g.geometry.nx;
  for (int r0 = row_lo, r1; r0 < row_hi; r0 = r1) {
    r1 = r0 + 1;
    while (r1 < row_hi && g.boids.start[r1 * nx] - g.boids.start[r0 * nx] < kChunkBoids) ++r1;
    find_boid_pairs(g, cut2, r0, r1, pairs);
    repel_kernel<kAllNear, kSingle>(law, single, pairs, kernel_threads);
    if (j_end == g.n_boids())
      accumulate<kAllAlign, kNematic, true>(g, pairs, align2, j_end, sums, aligns);
    else
      accumulate<kAllAlign, kNematic, false>(g, pairs, align2, j_end, sums, aligns);
  }
}

template <bool kAllNear, bool kAllAlign, bool kSingle, bool kNematic>
void all_blocks(const NeighbourGrid& g, const RepelLaw& law, const RepelLawSingle& single,
                double cut2, double align2, ForceScratch& s, int threads, BlockCut block_cut) {
  const std::vector<int> rows = row_blocks(g, block_cut);
  const int n_blocks = static_cast<int>(rows.size()) - 1;
  if (static_cast<int>(s.boid_pairs.size()) < n_blocks)
    s.boid_pairs.resize(n_blocks), s.pairs_from_below.resize(n_blocks);
  // One block (a small or a dense system) still shares its kernel among the threads.
  const int kernel_threads = n_blocks == 1 ? threads : 1;
  auto one = [&](int b) {
    block_forces<kAllNear, kAllAlign, kSingle, kNematic>(
        g, law, single, cut2, align2, rows[b], rows[b + 1], kernel_threads, s.boid_pairs[b],
        s.pairs_from_below[b], s.sums.data(), s.aligns.data());
  };
  if (threads > 1 && n_blocks > 1) {
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (int b = 0; b < n_blocks; ++b) one(b);
  } else {
    for (int b = 0; b < n_blocks; ++b) one(b);
  }
}

// Calls f.operator()<a, b>() with the two run-time flags as compile-time ones, so that each of the
// four kernels is compiled without the tests it does not need.
template <class F>
void with_flags(bool a, bool b, F&& f) {
  if (a && b)
    f.template operator()<true, true>();
  else if (a)
    f.template operator()<true, false>();
  else if (b)
    f.template operator()<false, true>();
  else
    f.template operator()<false, false>();
}

}  // namespace

void add_boid_forces(const Model& m, const NeighbourGrid& g, ForceScratch& s, Forces& f,
                     int threads, BlockCut block_cut) {
  const RepelLaw law(m);
  const double align2 = m.d_align * m.d_align;
  const double cut = m.cut_boid(), cut2 = cut * cut;
  const int nb = g.n_boids();
  s.sums.resize(static_cast<std::size_t>(nb));  // each block zeroes its own
  s.aligns.resize(static_cast<std::size_t>(nb));
  const RepelLawSingle single(m);
  const bool all_near = law.cut2 >= cut2, all_align = align2 >= cut2;
  const bool nematic = m.align_mode == AlignMode::nematic;
  const bool mixed = m.pair_precision == PairPrecision::mixed;
  with_flags(all_near, all_align, [&]<bool kAllNear, bool kAllAlign>() {
    with_flags(mixed, nematic, [&]<bool kSingle, bool kNematic>() {
      all_blocks<kAllNear, kAllAlign, kSingle, kNematic>(g, law, single, cut2, align2, s, threads,
                                                         block_cut);
    });
  });

  const BoidSums* sums = s.sums.data();
  const unsigned char* aligns = s.aligns.data();
  const v2d* vel = g.bv.data();
  parallel_for(threads, nb, [&](int i) {
    double ax, ay;
    const v4d fw = sums[i].fw;
    align_force(m, vel[i][0], vel[i][1], fw[2], fw[3], aligns[i] != 0, ax, ay);
    const int orig = g.boids.index[i];
    f.bx[orig] += ax + fw[0];
    f.by[orig] += ay + fw[1];
  });
}

void add_boid_forces_all_pairs(const Model& m, const State& s, Forces& f) {
  const RepelLaw law(m);
  const double align2 = m.d_align * m.d_align;
  const bool nematic = m.align_mode == AlignMode::nematic;
  for (int i = 0; i < s.n_boids(); ++i) {
    double wx = 0, wy = 0, fx = 0, fy = 0;
    int n_align = 0;
    for (int j = 0; j < s.n_boids(); ++j) {
      const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
      const double r2 = dx * dx + dy * dy;
      if (r2 == 0) continue;  // i itself, or a coincident boid: no direction, no force
      if (r2 < align2) {
        // Eq. (7); nematic: -v_j where v_i . v_j < 0.
        const double sign = nematic && s.vx[i] * s.vx[j] + s.vy[i] * s.vy[j] < 0 ? -1.0 : 1.0;
        wx += sign * s.vx[j], wy += sign * s.vy[j], ++n_align;
      }
      if (r2 < law.cut2) {
        const double k = law.over_r(std::sqrt(r2));
        fx += k * dx, fy += k * dy;
      }
    }
    double ax, ay;
    align_force(m, s.vx[i], s.vy[i], wx, wy, n_align > 0, ax, ay);
    f.bx[i] += ax + fx;
    f.by[i] += ay + fy;
  }
}

}  // namespace boidloop
