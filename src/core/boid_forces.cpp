#include "core/boid_forces.hpp"
#include "core/parallel.hpp"

#include <algorithm>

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

template <bool kAllNear>
void repel_kernel(const RepelLaw& law, PairList& pairs, int threads) {
  const int n = pairs.size();
  pairs.k.resize(static_cast<std::size_t>(n));
  // Chunks of 4096 pairs: long enough to vectorise, many enough to share among threads.
  constexpr int chunk = 4096;
  const int n_chunks = (n + chunk - 1) / chunk;
  if (!go_parallel(threads, n))
    return repel_range<kAllNear>(law, pairs.r2.data(), pairs.k.data(), 0, n);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int c = 0; c < n_chunks; ++c)
    repel_range<kAllNear>(law, pairs.r2.data(), pairs.k.data(), c * chunk,
                          std::min((c + 1) * chunk, n));
}

// Newton's third law pair by pair. Pairs come grouped by their first boid i, whose sums stay in
// registers; the partner j receives its share at once. Every boid thus receives its contributions
// in pair order, the same for any thread count. The four sums (fx, fy, wx, wy) of a boid travel as
// one vector, lane by lane the same operations as four scalars. kAllAlign: every listed pair
// aligns (d_align >= 2 d_repel, as at Table I); the bits are the same either way.
template <bool kAllAlign>
void accumulate(const NeighbourGrid& g, const PairList& pairs, double align2, BoidSums* sums,
                unsigned char* __restrict aligns) {
  const int nb = g.n_boids();
  const v2d* pos = g.bp.data();
  const v2d* vel = g.bv.data();
  const int* first = pairs.first.data();
  const int* partner = pairs.b.data();
  const double* k = pairs.k.data();
  const double* r2 = pairs.r2.data();
  for (int i = 0; i < nb; ++i) {
    v2d own_f{0, 0}, own_w{0, 0};
    unsigned char own_aligns = 0;
    const v2d pi = pos[i], vi = vel[i];
    const int lo = first[i], hi = first[i + 1];
    for (int p = lo; p < hi; ++p) {
      const int j = partner[p];
      // The same subtraction as in find_boid_pairs, so the same bits as the r2 it measured.
      const v2d f = k[p] * (pi - pos[j]);
      own_f += f;
      if constexpr (kAllAlign) {
        own_w += vel[j];
        sums[j].fw += concat(-f, vi);  // a - b is a + (-b), bit for bit
        aligns[j] = 1;
      } else {
        // Eq. (7): j != i and 0 < r < d_align. A 0/1 weight keeps the loop free of branches.
        const bool aligned = r2[p] < align2;
        const double w = aligned ? 1.0 : 0.0;
        own_w += w * vel[j];
        sums[j].fw += concat(-f, w * vi);
        aligns[j] |= aligned;
        own_aligns |= aligned;
      }
    }
    sums[i].fw += concat(own_f, own_w);
    if constexpr (kAllAlign) own_aligns = hi > lo;
    aligns[i] |= own_aligns;
  }
}

}  // namespace

void add_boid_forces(const Model& m, const NeighbourGrid& g, ForceScratch& s, Forces& f,
                     int threads) {
  const RepelLaw law(m);
  const double align2 = m.d_align * m.d_align;
  const double cut = m.cut_boid();
  PairList& pairs = s.boid_pairs;
  find_boid_pairs(g, cut * cut, pairs);
  if (law.cut2 >= cut * cut)
    repel_kernel<true>(law, pairs, threads);
  else
    repel_kernel<false>(law, pairs, threads);

  const int nb = g.n_boids();
  s.sums.assign(static_cast<std::size_t>(nb), BoidSums{v4d{0, 0, 0, 0}});
  s.aligns.assign(static_cast<std::size_t>(nb), 0);
  BoidSums* sums = s.sums.data();
  const unsigned char* aligns = s.aligns.data();
  if (align2 >= cut * cut)
    accumulate<true>(g, pairs, align2, sums, s.aligns.data());
  else
    accumulate<false>(g, pairs, align2, sums, s.aligns.data());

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
  for (int i = 0; i < s.n_boids(); ++i) {
    double wx = 0, wy = 0, fx = 0, fy = 0;
    int n_align = 0;
    for (int j = 0; j < s.n_boids(); ++j) {
      const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
      const double r2 = dx * dx + dy * dy;
      if (r2 == 0) continue;  // i itself, or a coincident boid: no direction, no force
      if (r2 < align2) wx += s.vx[j], wy += s.vy[j], ++n_align;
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
