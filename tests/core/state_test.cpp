#include "core/state.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace boidloop {
namespace {

TEST(State, ResizeZeroes) {
  State s;
  s.resize(3, 5);
  EXPECT_EQ(s.n_boids(), 3);
  EXPECT_EQ(s.n_nodes(), 5);
  EXPECT_EQ(s.vx[2], 0.0);
  EXPECT_EQ(s.uy[4], 0.0);
}

TEST(State, HashSeesEveryBitAndTheStep) {
  State s;
  s.resize(3, 5);
  const auto h0 = hash(s);
  for (auto member : {&State::x, &State::y, &State::vx, &State::vy, &State::nx, &State::ny,
                      &State::ux, &State::uy}) {
    State t = s;
    (t.*member)[0] = -0.0;  // one sign bit
    EXPECT_NE(hash(t), h0);
  }
  State t = s;
  t.step = 1;
  EXPECT_NE(hash(t), h0);
}

TEST(State, CentroidIsTheMeanInIndexOrder) {
  double cx = 0, cy = 0;
  centroid({1, 2, 6}, {-1, 0.5, 0.5}, cx, cy);
  EXPECT_EQ(cx, 3.0);
  EXPECT_EQ(cy, 0.0);
  // (0.1 + 0.2) + 0.3 rounds differently from 0.1 + (0.2 + 0.3): the sum runs from the first.
  centroid({0.1, 0.2, 0.3}, {0, 0, 0}, cx, cy);
  EXPECT_EQ(cx, ((0.1 + 0.2) + 0.3) / 3);
  centroid({}, {}, cx, cy);
  EXPECT_TRUE(std::isnan(cx) && std::isnan(cy));

  State s;
  s.resize(1, 2);
  s.x = {9}, s.nx = {1, 2}, s.ny = {4, 5};
  node_centroid(s, cx, cy);
  EXPECT_EQ(cx, 1.5);
  EXPECT_EQ(cy, 4.5);
}

}  // namespace
}  // namespace boidloop
