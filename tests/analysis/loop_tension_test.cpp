#include "analysis/loop_tension.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis_test_states.hpp"

namespace boidloop {
namespace {

TEST(LoopTension, ARegularPolygonCarriesItsStretch) {
  const Params p;
  const Model m = derive(p);
  const double radius = 1.01;
  const State s = testing::circle(p.n_nodes, radius, 0.3, -0.2);
  const double chord = 2 * radius * std::sin(testing::pi / p.n_nodes);
  EXPECT_NEAR(spring_tension(m, s), m.k_s * (chord - m.delta_s), 1e-9);
  EXPECT_GT(spring_tension(m, s), 0);
  EXPECT_LT(spring_tension(m, testing::circle(p.n_nodes, 0.99)), 0);
  EXPECT_EQ(spring_tension(m, State{}), 0.0);
}

}  // namespace
}  // namespace boidloop
