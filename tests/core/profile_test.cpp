#include "core/profile.hpp"

#include <gtest/gtest.h>

#include "core/simulation.hpp"

namespace boidloop {
namespace {

TEST(Profile, EveryPhaseOfAStepIsTimed) {
  Simulation sim{Params{}};
  sim.advance(20);
  const Profile& p = sim.profile();
  EXPECT_EQ(p.steps, 20);
  for (int k = 0; k < static_cast<int>(Phase::count); ++k) EXPECT_GT(p.ns[k], 0) << kPhaseNames[k];
  double sum = 0;
  for (int k = 0; k < static_cast<int>(Phase::count); ++k) sum += p.seconds(static_cast<Phase>(k));
  EXPECT_DOUBLE_EQ(sum, p.total_seconds());
}

}  // namespace
}  // namespace boidloop
