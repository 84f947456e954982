// The parts of the boid-boid phase at Table I (400 boids, after 1000 steps into the circulating
// state), each on the same grid over and over, beside what the CPU needs for their arithmetic
// alone: the floors of the roofline argument in docs/performance.md. Per pair (or candidate)
// figures are in the counters. A part repeated on one state runs warmer than in a step, whose
// branches see a new state each time, so the parts add up to less than the phase; the
// ...FreshStates benchmarks run the whole phase on a new state each time.
// Run: build/release/bench/kernel_bench [--benchmark_repetitions=5]

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/boid_forces.hpp"
#include "core/force_laws.hpp"
#include "core/interact_forces.hpp"
#include "core/simulation.hpp"

namespace {

using namespace boidloop;

// The grid of the default state after 1000 steps, and its boid-boid pairs.
struct Scene {
  Params params;
  Model model = derive(params);
  NeighbourGrid grid;
  PairList pairs;
  Scene() {
    Simulation sim(params);
    sim.set_threads(1);
    sim.advance(1000);
    grid.build(model, sim.state(), 1);
    const double cut = model.cut_boid();
    find_boid_pairs(grid, cut * cut, pairs);
  }
  std::vector<double> r2() const { return {pairs.r2.begin(), pairs.r2.begin() + pairs.n}; }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

// The grids of the 64 steps after the scene's: a phase run on each in turn meets a state its
// branches have not just seen, as in a step.
const std::vector<NeighbourGrid>& fresh_grids() {
  static const std::vector<NeighbourGrid> grids = [] {
    std::vector<NeighbourGrid> out(64);
    Simulation sim(scene().params);
    sim.set_threads(1);
    sim.advance(1000);
    for (NeighbourGrid& g : out) {
      sim.step();
      g.build(scene().model, sim.state(), 1);
    }
    return out;
  }();
  return grids;
}

void per_pair(benchmark::State& st, int n) {
  st.counters["pairs"] = n;
  st.counters["ns_per_pair"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(st.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Runs f over every pair distance, keeping the results from being optimised away.
template <class F>
void over_pairs(benchmark::State& st, F f) {
  const std::vector<double> r2 = scene().r2();
  std::vector<double> k(r2.size());
  const int n = static_cast<int>(r2.size());
  for (auto _ : st) {
    for (int p = 0; p < n; ++p) k[p] = f(r2[p]);
    benchmark::DoNotOptimize(k.data());
    benchmark::ClobberMemory();
  }
  per_pair(st, n);
}

// Eq. (4) as the step evaluates it: force / r = c e^{-r/d} / r from r^2.
void BM_RepelLaw(benchmark::State& st) {
  const RepelLaw law(scene().model);
  over_pairs(st, [law](double r2) { return law.over_r(std::sqrt(r2)); });
}

// Its square root and division alone: what the divider must do for every pair.
void BM_SqrtAndDivide(benchmark::State& st) {
  const double c = RepelLaw(scene().model).c;
  over_pairs(st, [c](double r2) { return c / std::sqrt(r2); });
}

// Its exponential alone.
void BM_Exponential(benchmark::State& st) {
  const double inv_d = RepelLaw(scene().model).inv_d;
  over_pairs(st, [inv_d](double r2) { return pmath::exp_negative(-r2 * inv_d); });
}

void BM_PairSearch(benchmark::State& st) {
  const Scene& s = scene();
  const double cut = s.model.cut_boid();
  PairList pairs;
  for (auto _ : st) find_boid_pairs(s.grid, cut * cut, pairs);
  per_pair(st, pairs.n);
}

// Runs a force phase, add(model, grid, scratch, forces, threads), on the scene; returns its
// scratch.
template <class Add>
ForceScratch time_forces(benchmark::State& st, Add add) {
  const Scene& s = scene();
  ForceScratch scratch;
  Forces f;
  f.reset(s.params.n_boids, s.params.n_nodes);
  for (auto _ : st) add(s.model, s.grid, scratch, f, 1);
  return scratch;
}

// The whole boid-boid phase: search, kernel, pair-order sums and alignment.
void BM_BoidForces(benchmark::State& st) {
  time_forces(st, [](auto&&... a) { add_boid_forces(a...); });
  per_pair(st, scene().pairs.n);
}

// The same with pair_precision = mixed (Eq. (4) in single precision): the difference from
// BM_BoidForces is what the kernel saves.
void BM_BoidForcesMixed(benchmark::State& st) {
  Model mixed = scene().model;
  mixed.pair_precision = PairPrecision::mixed;
  time_forces(st, [&mixed](const Model&, auto&&... a) { add_boid_forces(mixed, a...); });
  per_pair(st, scene().pairs.n);
}

// The whole phase again, on a new state each time (fresh_grids): what the repeated state hides.
// (Its ns_per_pair divides by the scene's pairs; each of the 64 states has about as many.)
void fresh_states(benchmark::State& st, PairPrecision precision) {
  const std::vector<NeighbourGrid>& grids = fresh_grids();
  Model m = scene().model;
  m.pair_precision = precision;
  ForceScratch scratch;
  Forces f;
  f.reset(scene().params.n_boids, scene().params.n_nodes);
  std::size_t k = 0;
  for (auto _ : st) add_boid_forces(m, grids[k++ % grids.size()], scratch, f, 1);
  per_pair(st, scene().pairs.n);
}
void BM_BoidForcesFreshStates(benchmark::State& st) {
  fresh_states(st, PairPrecision::double_precision);
}
void BM_BoidForcesMixedFreshStates(benchmark::State& st) {
  fresh_states(st, PairPrecision::mixed);
}

void BM_NodeBoidForces(benchmark::State& st) {
  const ForceScratch scratch = time_forces(st, [](auto&&... a) { add_interact_forces(a...); });
  st.counters["pairs"] = scratch.node_pairs.n;
}

void BM_Grid(benchmark::State& st) {
  Simulation sim(scene().params);
  sim.advance(1000);
  NeighbourGrid g;
  for (auto _ : st) g.build(scene().model, sim.state(), 1);
}

}  // namespace

BENCHMARK(BM_RepelLaw)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SqrtAndDivide)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Exponential)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PairSearch)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BoidForces)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BoidForcesMixed)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BoidForcesFreshStates)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BoidForcesMixedFreshStates)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NodeBoidForces)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Grid)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
