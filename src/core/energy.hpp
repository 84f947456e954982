#pragma once
// Potential energies whose negative gradients are the conservative forces: the finite-difference
// tests differentiate these, and diagnostics report them. All pair sums are O(N^2).

#include "core/model.hpp"
#include "core/state.hpp"

namespace boidloop {

double repel_energy(const Model& m, const State& s);     // sum_{i<j} m_boid U_repel e^{-r/d_repel}
double spring_energy(const Model& m, const State& s);    // Eq. (17)
double bend_energy(const Model& m, const State& s);      // Eq. (14)
double interact_energy(const Model& m, const State& s);  // sum F_interact d_interact e^{-r/d}
double kinetic_energy(const Model& m, const State& s);
/// sum over node pairs at least 3 apart along the loop of f_self_repel d_self_repel e^{-r/d}
/// (docs/model.md, Extensions); 0 when d_self_repel = 0.
double self_repel_energy(const Model& m, const State& s);

}  // namespace boidloop
