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
#include "core/initial.hpp"
#include "core/integrator.hpp"
#include "core/interact_forces.hpp"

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
}  // namespace

Simulation::Simulation(const Params& p) : Simulation(p, initial_state(validated(p))) {}

Simulation::Simulation(const Params& p, State initial)
    : params_(validated(p)), model_(derive(p)), state_(std::move(initial)) {
  if (state_.n_boids() != p.n_boids || state_.n_nodes() != p.n_nodes)
    throw std::invalid_argument("state has " + std::to_string(state_.n_boids()) + " boids and " +
                                std::to_string(state_.n_nodes()) +
                                " nodes; n_boids = " + std::to_string(p.n_boids) +
                                ", n_nodes = " + std::to_string(p.n_nodes));
  if (auto err = check_finite(state_, model_.dt))
    throw std::invalid_argument("initial state: " + *err);
}

void Simulation::set_params(const Params& p) {
  if (p.n_boids != params_.n_boids || p.n_nodes != params_.n_nodes)
    throw std::invalid_argument("n_boids and n_nodes cannot change without a restart");
  params_ = validated(p);
  model_ = derive(p);
}

void Simulation::step() {
  PhaseClock clock(profile_);
  grid_.build(model_, state_, threads_);
  forces_.reset(state_.n_boids(), state_.n_nodes(), threads_);
  clock.lap(Phase::grid);

  add_boid_forces(model_, grid_, scratch_, forces_, threads_);  // Eqs. (4)-(7)
  clock.lap(Phase::boid_forces);

  add_boundary_forces(model_, state_, forces_, threads_);  // Eqs. (15), (18), (19)
  clock.lap(Phase::boundary_forces);

  add_interact_forces(model_, grid_, scratch_, forces_, threads_);  // Eq. (20)
  clock.lap(Phase::interact_forces);

  integrate(model_, forces_, state_, threads_);
  clock.lap(Phase::integrate);

  auto err = check_finite(state_, model_.dt);
  clock.lap(Phase::check);
  ++profile_.steps;
  if (err) throw NonFiniteError(*err);
}

void Simulation::advance(std::int64_t n_steps) {
  for (std::int64_t k = 0; k < n_steps; ++k) step();
}

}  // namespace boidloop
