#include "core/loop_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace boidloop {
namespace {

Params with_bend_profile() {
  Params p;
  p.n_nodes = 4;
  p.alpha_bend_profile = "1 + s";
  return p;
}

TEST(LoopProfile, NoKeyAndNoFactorsIsTheUniformLoop) {
  EXPECT_EQ(check_profile(Params{}, LoopProfile{}), std::nullopt);
}

TEST(LoopProfile, AKeyWithoutItsFactorsOrFactorsWithoutAKeyIsRefused) {
  const auto missing = check_profile(with_bend_profile(), LoopProfile{});
  ASSERT_TRUE(missing.has_value());
  EXPECT_NE(missing->find("alpha_bend_profile is set but its factors were not evaluated"),
            std::string::npos)
      << *missing;
  Params p;
  p.n_nodes = 4;
  const auto stray = check_profile(p, LoopProfile{{}, {1, 1, 1, 1}, {}});
  ASSERT_TRUE(stray.has_value());
  EXPECT_NE(stray->find("mass_profile is uniform"), std::string::npos) << *stray;
}

TEST(LoopProfile, OneFactorPerNode) {
  const auto e = check_profile(with_bend_profile(), LoopProfile{{1, 2, 3}, {}, {}});
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->find("3 factors for n_nodes = 4"), std::string::npos) << *e;
  EXPECT_EQ(check_profile(with_bend_profile(), LoopProfile{{1, 2, 3, 4}, {}, {}}), std::nullopt);
}

TEST(LoopProfile, BendingMayVanishButMassesAndSpringsMayNot) {
  EXPECT_EQ(check_profile(with_bend_profile(), LoopProfile{{0, 0, 1, 1}, {}, {}}), std::nullopt);
  EXPECT_TRUE(check_profile(with_bend_profile(), LoopProfile{{-1, 0, 1, 1}, {}, {}}));
  EXPECT_TRUE(check_profile(with_bend_profile(), LoopProfile{{NAN, 0, 1, 1}, {}, {}}));
  Params p;
  p.n_nodes = 4;
  p.mass_profile = p.k_spring_profile = "s";
  EXPECT_EQ(check_profile(p, LoopProfile{{}, {1, 1, 1, 1}, {1, 1, 1, 1}}), std::nullopt);
  const auto massless = check_profile(p, LoopProfile{{}, {1, 0, 1, 1}, {1, 1, 1, 1}});
  ASSERT_TRUE(massless.has_value());
  EXPECT_NE(massless->find("mass_profile: factor 1 is 0: must be > 0"), std::string::npos)
      << *massless;
  EXPECT_TRUE(check_profile(p, LoopProfile{{}, {1, 1, 1, 1}, {1, 1, INFINITY, 1}}));
}

}  // namespace
}  // namespace boidloop
