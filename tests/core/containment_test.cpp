#include "core/containment.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/initial.hpp"
#include "core/rng.hpp"

namespace boidloop {
namespace {

TEST(Containment, PointInSquareAndConcavePolygon) {
  const double sx[] = {0, 1, 1, 0}, sy[] = {0, 0, 1, 1};
  EXPECT_TRUE(inside_polygon(0.5, 0.5, sx, sy, 4));
  EXPECT_FALSE(inside_polygon(1.5, 0.5, sx, sy, 4));
  EXPECT_FALSE(inside_polygon(0.5, -0.1, sx, sy, 4));
  // A "U": the notch is outside.
  const double ux[] = {0, 3, 3, 2, 2, 1, 1, 0}, uy[] = {0, 0, 3, 3, 1, 1, 3, 3};
  EXPECT_FALSE(inside_polygon(1.5, 2, ux, uy, 8));
  EXPECT_TRUE(inside_polygon(0.5, 2, ux, uy, 8));
  EXPECT_TRUE(inside_polygon(1.5, 0.5, ux, uy, 8));
}

TEST(Containment, CountsBoidsOutsideTheLoop) {
  State s = initial_state(Params{});
  EXPECT_EQ(count_escaped(s), 0);
  s.x[0] = 1.2;
  s.x[7] = -3;
  EXPECT_EQ(count_escaped(s), 2);
}

TEST(Containment, StripCountAgreesWithTheFullTestOnACorrugatedLoop) {
  State s = initial_state(Params{});
  for (int k = 0; k < s.n_nodes(); ++k) {  // a star-shaped, strongly corrugated loop
    const double th = 2 * M_PI * k / s.n_nodes(), r = 1 + 0.3 * std::cos(7 * th);
    s.nx[k] = r * std::cos(th) + 3.0, s.ny[k] = r * std::sin(th) - 1.0;
  }
  for (int i = 0; i < s.n_boids(); ++i) {
    s.x[i] = 3.0 + 2.8 * (rng::uniform(5, i, 0) - 0.5);
    s.y[i] = -1.0 + 2.8 * (rng::uniform(5, i, 1) - 0.5);
  }
  int expected = 0;
  for (int i = 0; i < s.n_boids(); ++i)
    expected += !inside_polygon(s.x[i], s.y[i], s.nx.data(), s.ny.data(), s.n_nodes());
  EXPECT_GT(expected, 50);
  EXPECT_LT(expected, 350);
  EXPECT_EQ(count_escaped(s), expected);
}

}  // namespace
}  // namespace boidloop
