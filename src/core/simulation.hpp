#pragma once
// Simulation: Params -> Model, a State, and the step that advances it.

#include <cstdint>

#include "core/cell_grid.hpp"
#include "core/force_buffers.hpp"
#include "core/model.hpp"
#include "core/params.hpp"
#include "core/profile.hpp"
#include "core/state.hpp"

namespace boidloop {

/// The number of steps of a run of duration t_max: round(t_max/dt), counted as an integer.
std::int64_t steps_for(double t_max, double dt);

/// The threads OpenMP would use by default (1 in a build without OpenMP).
int max_threads();

class Simulation {
 public:
  /// Starts from the initial conditions of Appendix A1 (initial_state). Throws
  /// std::invalid_argument naming the key when `p` is out of range, or when `f` does not go with
  /// its profile keys (check_profile; io/loop_profile.hpp evaluates them).
  explicit Simulation(const Params& p, LoopProfile f = {});
  /// Starts from `initial`, whose sizes must equal p.n_boids and p.n_nodes.
  Simulation(const Params& p, State initial, LoopProfile f = {});

  /// One step: grid, boid forces, boundary forces, node-boid forces, self-repulsion, integrate,
  /// check.
  /// Throws NonFiniteError, leaving the state of the failed step for inspection.
  void step();
  void advance(std::int64_t n_steps);

  /// Replaces the parameters without restarting (n_boids and n_nodes must stay); the loop's
  /// factors stay, so its profile keys must too.
  void set_params(const Params& p);
  /// The same with new factors for the profile keys of `p`.
  void set_params(const Params& p, LoopProfile f);
  /// Threads used inside a step; the results are the same bits for any count.
  void set_threads(int n) { threads_ = n < 1 ? 1 : n; }
  int threads() const { return threads_; }

  /// The state, boids in the order of the initial state (the simulation keeps them in the
  /// order of the grid's cells, which keeps memory access in sequence; this view is rebuilt
  /// when asked for after a step). The reference stays valid until the next step.
  const State& state() const;
  std::int64_t step_count() const { return state_.step; }
  const Params& params() const { return params_; }
  const Model& model() const { return model_; }
  const LoopProfile& loop_profile() const { return loop_profile_; }
  const Profile& profile() const { return profile_; }
  double time() const { return static_cast<double>(state_.step) * model_.dt; }

 private:
  void to_cell_order();

  Params params_;
  LoopProfile loop_profile_;
  Model model_;
  State state_;          // boids in the order of the last step's grid (cell order)
  std::vector<int> id_;  // the initial index of each boid of state_
  mutable State view_;   // state_ with the boids in initial order, for state()
  mutable bool view_stale_ = true;
  NeighbourGrid grid_;  // scratch: rebuilt every step from state_
  Forces forces_;       // scratch
  ForceScratch scratch_;
  NoiseScratch noise_;  // scratch of the integrator's noise
  Profile profile_;
  int threads_ = 1;
};

}  // namespace boidloop
