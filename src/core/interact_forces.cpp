#include "core/interact_forces.hpp"

namespace boidloop {

namespace {

// The force on a particle at (xi, yi) from one of the other kind at (xj, yj); zero at r = 0.
inline void pair(const Model& m, double cut2, double xi, double yi, double xj, double yj,
                 double& fx, double& fy) {
  const double dx = xi - xj, dy = yi - yj;
  const double r2 = dx * dx + dy * dy;
  if (r2 == 0 || r2 >= cut2) return;
  const double k = interact_over_r(m, std::sqrt(r2));
  fx += k * dx;
  fy += k * dy;
}

// Sums over the particles of `other` in the 3x3 cells around each particle of `self`, and adds the
// total to out_x/out_y at the particle's own index.
void sweep(const Model& m, const GridGeometry& geo, const CellList& self, const double* sx,
           const double* sy, const CellList& other, const double* ox, const double* oy,
           double* out_x, double* out_y, int threads) {
  const double cut2 = m.cut_interact() * m.cut_interact();
  const int n = static_cast<int>(self.index.size());
#pragma omp parallel for num_threads(threads) if (threads > 1) schedule(static)
  for (int k = 0; k < n; ++k) {
    const int cell = self.cell[k];
    const int cx = cell % geo.nx, cy = cell / geo.nx;
    double fx = 0, fy = 0;
    for (int ny = cy - 1; ny <= cy + 1; ++ny) {
      if (ny < 0 || ny >= geo.ny) continue;
      for (int nx = cx - 1; nx <= cx + 1; ++nx) {
        if (nx < 0 || nx >= geo.nx) continue;
        const int nc = ny * geo.nx + nx;
        for (int j = other.start[nc]; j < other.start[nc + 1]; ++j)
          pair(m, cut2, sx[k], sy[k], ox[j], oy[j], fx, fy);
      }
    }
    const int i = self.index[k];
    out_x[i] += fx;
    out_y[i] += fy;
  }
}

}  // namespace

void add_interact_forces(const Model& m, const NeighbourGrid& g, Forces& f, int threads) {
  sweep(m, g.geometry, g.boids, g.bx.data(), g.by.data(), g.nodes, g.nx.data(), g.ny.data(),
        f.bx.data(), f.by.data(), threads);
  sweep(m, g.geometry, g.nodes, g.nx.data(), g.ny.data(), g.boids, g.bx.data(), g.by.data(),
        f.nx.data(), f.ny.data(), threads);
}

void add_interact_forces_all_pairs(const Model& m, const State& s, Forces& f) {
  const double cut2 = m.cut_interact() * m.cut_interact();
  for (int i = 0; i < s.n_boids(); ++i) {
    double fx = 0, fy = 0;
    for (int j = 0; j < s.n_nodes(); ++j) pair(m, cut2, s.x[i], s.y[i], s.nx[j], s.ny[j], fx, fy);
    f.bx[i] += fx;
    f.by[i] += fy;
  }
  for (int j = 0; j < s.n_nodes(); ++j) {
    double fx = 0, fy = 0;
    for (int i = 0; i < s.n_boids(); ++i) pair(m, cut2, s.nx[j], s.ny[j], s.x[i], s.y[i], fx, fy);
    f.nx[j] += fx;
    f.ny[j] += fy;
  }
}

}  // namespace boidloop
