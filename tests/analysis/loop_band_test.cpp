#include "analysis/loop_band.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/observables.hpp"
#include "analysis_test_states.hpp"

namespace boidloop {
namespace {

using testing::pi;

// LoopBand against the distance over all segments, at points spread over and beyond the loop.
void expect_agrees(const State& s, double band, std::uint64_t seed) {
  const LoopBand loop(s, band);
  int near = 0;
  for (int k = 0; k < 20000; ++k) {
    const double x = 3 * (2 * rng::uniform(seed, k, 0) - 1);
    const double y = 3 * (2 * rng::uniform(seed, k, 1) - 1);
    const double d = distance_to_loop(s, x, y);
    if (std::fabs(d - band) < 1e-12) continue;  // too close to call
    ASSERT_EQ(loop.near(x, y), d < band) << "(" << x << ", " << y << ") at " << d;
    near += d < band;
  }
  EXPECT_GT(near, 100);
}

TEST(LoopBand, AgreesWithTheDistanceToEverySegment) {
  State s;
  testing::set_ring(s, 150, [](double th) { return 1 + 0.2 * std::cos(7 * th); });
  for (double band : {0.01, 0.1, 0.5}) expect_agrees(s, band, 1);
  testing::set_ring(
      s, 150, [](double th) { return 1.5 + 0.5 * std::sin(3 * th); }, 0.4, -0.2);
  expect_agrees(s, 0.1, 2);
}

TEST(LoopBand, LongSegmentsAndFewNodes) {
  State s;
  testing::set_ring(s, 5, [](double) { return 2.0; });  // a pentagon with sides of 2.35
  expect_agrees(s, 0.1, 3);
  expect_agrees(s, 0.3, 4);
}

TEST(LoopBand, NothingIsNearAnEmptyLoopOrAZeroBand) {
  EXPECT_FALSE(LoopBand(State{}, 0.1).near(0, 0));
  const State ring = testing::circle(150);
  EXPECT_FALSE(LoopBand(ring, 0.0).near(1, 0));
  EXPECT_TRUE(LoopBand(ring, 1e-6).near(1, 0));
}

}  // namespace
}  // namespace boidloop
