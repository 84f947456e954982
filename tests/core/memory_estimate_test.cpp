#include "core/memory_estimate.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace boidloop {
namespace {

TEST(MemoryEstimate, GrowsWithTheSizesTheCutoffsAndTheSamples) {
  const Params p;
  const MemoryEstimate base = estimate_memory(p);
  EXPECT_GT(base.particles, 0);
  EXPECT_GT(base.pairs, 0);
  EXPECT_GT(base.samples, 0);
  // Table I: 10000 steps sampled every 10 and framed every 100.
  EXPECT_EQ(base.n_samples, 10000 / 10 + 10000 / 100 + 2);

  Params more = p;
  more.n_boids *= 10;
  EXPECT_GT(estimate_memory(more).particles / base.particles, 8);  // the nodes stay
  EXPECT_NEAR(estimate_memory(more).pairs / base.pairs, 100, 10);  // N^2 (c/R)^2 pairs

  Params longer = p;
  longer.t_max *= 10;
  EXPECT_NEAR(estimate_memory(longer).samples / base.samples, 10, 0.1);
  longer.sample_every *= 10;
  longer.gsd_every = 0;
  EXPECT_LT(estimate_memory(longer).samples, base.samples);
}

TEST(MemoryEstimate, AllPairsOnceTheCutoffSpansTheLoop) {
  Params p;
  p.n_boids = 1000;
  p.d_align = 2;
  const double all = estimate_memory(p).pairs;
  p.d_align = 20;
  EXPECT_EQ(estimate_memory(p).pairs, all);
  EXPECT_GE(all, 20.0 * 0.5 * 1000 * 999);  // every pair, 20 bytes each
}

// The largest run the table allows holds its numbers: no overflow to infinity.
TEST(MemoryEstimate, StaysFiniteAtTheEndsOfTheRanges) {
  Params p;
  p.n_boids = 10000000;
  p.n_nodes = 10000000;
  p.d_align = 1000;
  p.t_max = 1e9;
  p.dt = 1e-3;
  p.sample_every = 1;
  const MemoryEstimate e = estimate_memory(p);
  EXPECT_TRUE(std::isfinite(e.total()));
  EXPECT_GT(e.total(), 1e15);
}

TEST(MemoryEstimate, BytesAreWrittenInBinaryUnits) {
  EXPECT_EQ(format_bytes(512), "512 bytes");
  EXPECT_EQ(format_bytes(4096), "4.0 KiB");
  EXPECT_EQ(format_bytes(1.5 * 1024 * 1024 * 1024), "1.5 GiB");
}

// Cohesion lists the pairs within d_cohere once more; off (the default) it counts nothing, whatever
// d_cohere is.
TEST(MemoryEstimate, CohesionAddsItsPairsOnlyWhenOn) {
  Params p;
  const double base = estimate_memory(p).pairs;
  p.d_cohere = 0.8;
  EXPECT_EQ(estimate_memory(p).pairs, base);
  p.alpha_cohere = 1;
  // Within 0.8 of a boid, crowded: every other boid (the estimate's cap), against some 10 within
  // the default cutoffs.
  EXPECT_GT(estimate_memory(p).pairs, 4 * base);
}

}  // namespace
}  // namespace boidloop
