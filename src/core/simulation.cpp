#include "core/simulation.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/boid_forces.hpp"
#include "core/boundary_forces.hpp"
#include "core/checks.hpp"
#include "core/cohere_forces.hpp"
#include "core/initial.hpp"
#include "core/integrator.hpp"
#include "core/interact_forces.hpp"
#include "core/parallel.hpp"
#include "core/self_repel_forces.hpp"

namespace boidloop {

std::int64_t steps_for(double t_max, double dt) {
  return std::llround(t_max / dt);
}

int max_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

namespace {
const Params& validated(const Params& p) {
  if (auto err = validate(p)) throw std::invalid_argument(*err);
  return p;
}

LoopProfile matched(const Params& p, LoopProfile f) {
  if (auto err = check_profile(p, f)) throw std::invalid_argument(*err);
  return f;
}
}  // namespace

Simulation::Simulation(const Params& p, LoopProfile f)
    : Simulation(p, initial_state(validated(p)), std::move(f)) {}

Simulation::Simulation(const Params& p, State initial, LoopProfile f)
    : params_(validated(p)),
      loop_profile_(matched(p, std::move(f))),
      model_(derive(p, loop_profile_)),
      state_(std::move(initial)) {
  if (state_.n_boids() != p.n_boids || state_.n_nodes() != p.n_nodes)
    throw std::invalid_argument("state has " + std::to_string(state_.n_boids()) + " boids and " +
                                std::to_string(state_.n_nodes()) +
                                " nodes; n_boids = " + std::to_string(p.n_boids) +
                                ", n_nodes = " + std::to_string(p.n_nodes));
  if (auto err = check_finite(state_, model_.dt))
    throw std::invalid_argument("initial state: " + *err);
  id_.resize(static_cast<std::size_t>(state_.n_boids()));
  for (int i = 0; i < state_.n_boids(); ++i) id_[i] = i;
}

const State& Simulation::state() const {
  if (!view_stale_) return view_;
  const int n = state_.n_boids();
  view_.resize(n, state_.n_nodes());
  for (int k = 0; k < n; ++k) {
    const int i = id_[k];
    view_.x[i] = state_.x[k], view_.y[i] = state_.y[k];
    view_.vx[i] = state_.vx[k], view_.vy[i] = state_.vy[k];
  }
  view_.nx = state_.nx, view_.ny = state_.ny, view_.ux = state_.ux, view_.uy = state_.uy;
  view_.step = state_.step;
  view_stale_ = false;
  return view_;
}

// Stores the boids in the order of the grid just built (its copies are that order already), so
// that this step's forces and integration, and the next step's grid, read memory in sequence.
// Which boid is which travels in id_; the grid orders boids by id within a cell, so the order of
// every sum is the same as with the boids in their initial order.
void Simulation::to_cell_order() {
  const int n = state_.n_boids();
  std::vector<int>& index = grid_.boids.index;
  parallel_for(threads_, n, [&](int k) {
    state_.x[k] = grid_.bx[k], state_.y[k] = grid_.by[k];
    state_.vx[k] = grid_.bv[k][0], state_.vy[k] = grid_.bv[k][1];
    index[k] = k;
  });
  id_.swap(grid_.ids);
}

void Simulation::set_params(const Params& p) {
  if (p.alpha_bend_profile != params_.alpha_bend_profile ||
      p.mass_profile != params_.mass_profile || p.k_spring_profile != params_.k_spring_profile)
    throw std::invalid_argument("a new profile key needs its factors: set_params(p, f)");
  set_params(p, loop_profile_);
}

void Simulation::set_params(const Params& p, LoopProfile f) {
  if (p.n_boids != params_.n_boids || p.n_nodes != params_.n_nodes)
    throw std::invalid_argument("n_boids and n_nodes cannot change without a restart");
  validated(p);
  loop_profile_ = matched(p, std::move(f));
  params_ = p;
  model_ = derive(p, loop_profile_);
}

void Simulation::step() {
  PhaseClock clock(profile_);
  view_stale_ = true;
  grid_.build(model_, state_, threads_, id_.data());
  to_cell_order();
  forces_.reset(state_.n_boids(), state_.n_nodes(), threads_);
  clock.lap(Phase::grid);

  add_boid_forces(model_, grid_, scratch_, forces_, threads_);  // Eqs. (4)-(7)
  if (model_.cohesion()) add_cohere_forces(model_, grid_, scratch_, forces_, threads_);
  clock.lap(Phase::boid_forces);

  add_boundary_forces(model_, state_, forces_, threads_);  // Eqs. (15), (18), (19)
  clock.lap(Phase::boundary_forces);

  add_interact_forces(model_, grid_, scratch_, forces_, threads_);  // Eq. (20)
  clock.lap(Phase::interact_forces);

  if (model_.self_repulsion())  // docs/model.md, Extensions
    add_self_repel_forces(model_, state_, scratch_.self_repel_cells, forces_);
  clock.lap(Phase::self_repel_forces);

  integrate(model_, forces_, state_, threads_, id_.data(), &noise_);
  clock.lap(Phase::integrate);

  auto err = check_finite(state_, model_.dt);
  clock.lap(Phase::check);
  ++profile_.steps;
  if (err) {
    // The same check on the boids in initial order names the culprit by its initial index.
    const auto named = check_finite(state(), model_.dt);
    throw NonFiniteError(named ? *named : *err);
  }
}

void Simulation::advance(std::int64_t n_steps) {
  for (std::int64_t k = 0; k < n_steps; ++k) step();
}

}  // namespace boidloop
