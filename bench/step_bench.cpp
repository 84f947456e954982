// One step at the default parameters, per phase: N_boids = 400, 1600, 6400 at R fixed (denser),
// and at fixed density (R = sqrt(N/400) R_0, Params::similar_at_fixed_density) up to 1e6.
// Rates are per second of wall time, which is what more threads shorten.
// Each twice: pair_precision = double (BM_Step...) and mixed (BM_Step...Mixed).
// BM_StepExtensions: Table I with every extension off, then with one on (docs/model.md,
// Extensions): what each term costs a step.
// Run: build/release/bench/step_bench [--benchmark_filter=...] [--benchmark_repetitions=5]

#include <benchmark/benchmark.h>

#include <string>

#include "core/simulation.hpp"

namespace {

using boidloop::Params;
using boidloop::Phase;
using boidloop::Simulation;

// Warm up into the circulating state (boids pressed against the wall) before timing.
Simulation warmed(const Params& p, int warmup, int threads) {
  Simulation sim(p);
  sim.set_threads(threads);
  sim.advance(warmup);
  return sim;
}

void report(benchmark::State& st, const Simulation& sim, const boidloop::Profile& before) {
  const auto& now = sim.profile();
  const double steps = static_cast<double>(now.steps - before.steps);
  for (int k = 0; k < static_cast<int>(Phase::count); ++k)
    st.counters[std::string(boidloop::kPhaseNames[k]) + "_us"] =
        1e-3 * static_cast<double>(now.ns[k] - before.ns[k]) / steps;
  const double particles = sim.params().n_boids + sim.params().n_nodes;
  st.counters["particle_steps/s"] = benchmark::Counter(
      particles * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["n_nodes"] = sim.params().n_nodes;
}

void run(benchmark::State& st, const Params& p, int warmup) {
  Simulation sim = warmed(p, warmup, static_cast<int>(st.range(1)));
  const boidloop::Profile before = sim.profile();
  for (auto _ : st) sim.step();
  report(st, sim, before);
}

Params with_precision(Params p, boidloop::PairPrecision precision) {
  p.pair_precision = precision;
  return p;
}

template <boidloop::PairPrecision kPrecision>
void BM_StepFixedRadius(benchmark::State& st) {
  Params p = with_precision(Params{}, kPrecision);
  p.n_boids = static_cast<int>(st.range(0));
  run(st, p, p.n_boids <= 1600 ? 1000 : 200);
}

template <boidloop::PairPrecision kPrecision>
void BM_StepFixedDensity(benchmark::State& st) {
  const Params p = with_precision(
      boidloop::similar_at_fixed_density(Params{}, static_cast<int>(st.range(0))), kPrecision);
  run(st, p, st.range(0) <= 6400 ? 500 : st.range(0) <= 102400 ? 50 : 10);
}

// The two tables for one arithmetic: R fixed, and fixed density up to 10^6 boids.
template <boidloop::PairPrecision kPrecision>
void register_tables(const std::string& suffix) {
  benchmark::RegisterBenchmark(("BM_StepFixedRadius" + suffix).c_str(),
                               BM_StepFixedRadius<kPrecision>)
      ->ArgsProduct({{400, 1600, 6400}, {1, 2}})
      ->ArgNames({"N", "threads"})
      ->UseRealTime()
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("BM_StepFixedDensity" + suffix).c_str(),
                               BM_StepFixedDensity<kPrecision>)
      ->ArgsProduct({{400, 1600, 6400, 25600, 102400, 1000000}, {1, 2}})
      ->ArgNames({"N", "threads"})
      ->UseRealTime()
      ->Unit(benchmark::kMicrosecond);
}

// Table I (400 boids), one thread, with the extension `which` on: 0 none, 1 noise_rot = 0.5,
// 2 reverse_rate = 0.5, 3 align_mode = nematic, 4 alpha_cohere = 1.
void BM_StepExtensions(benchmark::State& st) {
  Params p;
  switch (st.range(0)) {
    case 1:
      p.noise_rot = 0.5;
      break;
    case 2:
      p.reverse_rate = 0.5;
      break;
    case 3:
      p.align_mode = boidloop::AlignMode::nematic;
      break;
    case 4:
      p.alpha_cohere = 1;
      break;
    default:
      break;
  }
  run(st, p, 1000);
}

}  // namespace

int main(int argc, char** argv) {
  register_tables<boidloop::PairPrecision::double_precision>("");  // the reference arithmetic
  register_tables<boidloop::PairPrecision::mixed>("Mixed");        // single-precision repel law
  benchmark::RegisterBenchmark("BM_StepExtensions", BM_StepExtensions)
      ->ArgsProduct({{0, 1, 2, 3, 4}, {1}})
      ->ArgNames({"which", "threads"})
      ->UseRealTime()
      ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
