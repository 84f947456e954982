#include "core/containment.hpp"

#include <gtest/gtest.h>

#include "core/initial.hpp"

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

}  // namespace
}  // namespace boidloop
