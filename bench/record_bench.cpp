// The cost of recording: a default run's steps alone, with the time series recorded every 10
// steps (observables and 40 boundary modes), with the complex modes c_1..c_40 beside it (what a
// run records every sample), one sample of those modes alone, and with a GSD frame every 100
// steps.
// Run: build/release/bench/record_bench --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include <filesystem>

#include "analysis/mode_series.hpp"
#include "analysis/timeseries.hpp"
#include "core/simulation.hpp"
#include "io/gsd.hpp"

namespace {

using boidloop::Params;
using boidloop::Simulation;

constexpr int kBlock = 100;  // steps per benchmark iteration

Simulation warmed() {
  Simulation sim{Params{}};
  sim.advance(1000);
  return sim;
}

void BM_Steps(benchmark::State& st) {
  Simulation sim = warmed();
  for (auto _ : st) sim.advance(kBlock);
  st.counters["us_per_step"] =
      benchmark::Counter(kBlock * static_cast<double>(st.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_StepsAndTimeSeries(benchmark::State& st) {
  Simulation sim = warmed();
  boidloop::TimeSeries ts;
  for (auto _ : st)
    for (int k = 0; k < kBlock; ++k) {
      sim.step();
      if (sim.state().step % 10 == 0) ts.record(sim.state(), sim.params().dt);
    }
  st.counters["us_per_step"] =
      benchmark::Counter(kBlock * static_cast<double>(st.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_StepsTimeSeriesAndModes(benchmark::State& st) {
  Simulation sim = warmed();
  boidloop::TimeSeries ts;
  boidloop::ModeSeries ms;
  for (auto _ : st)
    for (int k = 0; k < kBlock; ++k) {
      sim.step();
      if (sim.state().step % 10 == 0) {
        ts.record(sim.state(), sim.params().dt);
        ms.record(sim.state(), sim.params().dt);
      }
    }
  st.counters["us_per_step"] =
      benchmark::Counter(kBlock * static_cast<double>(st.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// One sample of the complex modes alone, of a warmed default state: a tenth of it is what
// recording them every 10 steps adds to a step.
void BM_ModeSample(benchmark::State& st) {
  const Simulation sim = warmed();
  const boidloop::State& s = sim.state();
  for (auto _ : st) {
    boidloop::ModeSeries ms;
    ms.record(s, sim.params().dt);
    benchmark::DoNotOptimize(ms.samples().back().c.data());
  }
}

void BM_StepsAndGsd(benchmark::State& st) {
  Simulation sim = warmed();
  const auto path = std::filesystem::temp_directory_path() / "boidloop_record_bench.gsd";
  {
    boidloop::io::GsdWriter gsd(path.string());
    for (auto _ : st) {
      sim.advance(kBlock);
      gsd.write_frame(sim.state(), sim.time(), {{"mean_speed", 1.0}});
    }
  }
  std::filesystem::remove(path);
  st.counters["us_per_step"] =
      benchmark::Counter(kBlock * static_cast<double>(st.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_Steps)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepsAndTimeSeries)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepsTimeSeriesAndModes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ModeSample)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepsAndGsd)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
