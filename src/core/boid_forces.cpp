#include "core/boid_forces.hpp"

namespace boidloop {

namespace {

// What boid i gathers from its neighbours: the velocity sum w of Eq. (7) and the repel sum of
// Eq. (4).
struct Gather {
  double wx = 0, wy = 0;
  int n_align = 0;
  double fx = 0, fy = 0;
};

struct Cutoffs {
  double align2, repel2;
  explicit Cutoffs(const Model& m)
      : align2(m.d_align * m.d_align), repel2(m.cut_repel() * m.cut_repel()) {}
};

// One candidate j for boid i. r = 0 (i itself, or a coincident boid) contributes nothing.
inline void gather_pair(const Model& m, const Cutoffs& c, double xi, double yi, double xj,
                        double yj, double vxj, double vyj, Gather& g) {
  const double dx = xi - xj, dy = yi - yj;
  const double r2 = dx * dx + dy * dy;
  if (r2 == 0) return;
  if (r2 < c.align2) {
    g.wx += vxj;
    g.wy += vyj;
    ++g.n_align;
  }
  if (r2 < c.repel2) {
    const double k = repel_over_r(m, std::sqrt(r2));
    g.fx += k * dx;
    g.fy += k * dy;
  }
}

inline void finish(const Model& m, double vx, double vy, const Gather& g, double& fx, double& fy) {
  double ax, ay;
  align_force(m, vx, vy, g.wx, g.wy, g.n_align > 0, ax, ay);
  fx += ax + g.fx;
  fy += ay + g.fy;
}

}  // namespace

void add_boid_forces(const Model& m, const NeighbourGrid& grid, Forces& f, int threads) {
  const Cutoffs c(m);
  const GridGeometry& geo = grid.geometry;
  const CellList& cl = grid.boids;
  const int n_cells = geo.n_cells();
#pragma omp parallel for num_threads(threads) if (threads > 1) schedule(static)
  for (int cell = 0; cell < n_cells; ++cell) {
    const int cx = cell % geo.nx, cy = cell / geo.nx;
    for (int k = cl.start[cell]; k < cl.start[cell + 1]; ++k) {
      Gather g;
      const double xi = grid.bx[k], yi = grid.by[k];
      for (int ny = cy - 1; ny <= cy + 1; ++ny) {
        if (ny < 0 || ny >= geo.ny) continue;
        for (int nx = cx - 1; nx <= cx + 1; ++nx) {
          if (nx < 0 || nx >= geo.nx) continue;
          const int nc = ny * geo.nx + nx;
          for (int j = cl.start[nc]; j < cl.start[nc + 1]; ++j)
            gather_pair(m, c, xi, yi, grid.bx[j], grid.by[j], grid.bvx[j], grid.bvy[j], g);
        }
      }
      const int i = cl.index[k];
      finish(m, grid.bvx[k], grid.bvy[k], g, f.bx[i], f.by[i]);
    }
  }
}

void add_boid_forces_all_pairs(const Model& m, const State& s, Forces& f) {
  const Cutoffs c(m);
  for (int i = 0; i < s.n_boids(); ++i) {
    Gather g;
    for (int j = 0; j < s.n_boids(); ++j)
      gather_pair(m, c, s.x[i], s.y[i], s.x[j], s.y[j], s.vx[j], s.vy[j], g);
    finish(m, s.vx[i], s.vy[i], g, f.bx[i], f.by[i]);
  }
}

}  // namespace boidloop
