#include "core/state.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace boidloop
