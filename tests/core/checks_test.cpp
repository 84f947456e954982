#include "core/checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace boidloop {
namespace {

TEST(Checks, FiniteStatePasses) {
  State s;
  s.resize(4, 6);
  EXPECT_FALSE(check_finite(s, 0.005));
}

TEST(Checks, NamesTheParticleTheQuantityAndTheStep) {
  State s;
  s.resize(4, 6);
  s.step = 1234;
  s.vx[2] = std::nan("");
  auto msg = check_finite(s, 0.005);
  ASSERT_TRUE(msg);
  EXPECT_EQ(*msg, "boid 2: vx = nan at step 1234 (t = 6.17)");
  s.vx[2] = 0;
  s.uy[5] = std::numeric_limits<double>::infinity();
  msg = check_finite(s, 0.005);
  ASSERT_TRUE(msg);
  EXPECT_EQ(msg->rfind("node 5: uy = inf", 0), 0u) << *msg;
}

}  // namespace
}  // namespace boidloop
