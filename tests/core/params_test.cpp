#include "core/params.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace boidloop {
namespace {

TEST(Params, DefaultsAreTableOneWithTheDefaultSeries) {
  const Params p;
  EXPECT_EQ(p.n_boids, 400);
  EXPECT_EQ(p.n_nodes, 150);
  EXPECT_EQ(p.mass_ratio, 10);
  EXPECT_EQ(p.alpha_align, 3);
  EXPECT_EQ(p.d_align, 0.2);
  EXPECT_EQ(p.u_repel, 0.1);
  EXPECT_EQ(p.d_repel, 0.1);
  EXPECT_EQ(p.alpha_bend, 1e-3);
  EXPECT_EQ(p.gamma_damp, 0.1);
  EXPECT_EQ(p.k_spring, 2e4);
  EXPECT_EQ(p.f_interact, 1.5);
  EXPECT_EQ(p.d_interact, 0.02);
  EXPECT_EQ(p.dt, 0.005);
  EXPECT_EQ(p.t_max, 50);
  EXPECT_EQ(p.start, Start::rotating);
  EXPECT_EQ(p.integrator, Integrator::semi_implicit);
  EXPECT_FALSE(validate(p));
}

TEST(Params, EveryKeyHasASpecAndRoundTripsThroughGetAndSet) {
  const Params defaults;
  for (const auto& spec : key_specs()) {
    Params p;
    if (spec.type == KeyType::choice) continue;
    const double v = get_number(defaults, spec.name);
    EXPECT_FALSE(set_number(p, spec.name, v)) << spec.name;
    EXPECT_EQ(p, defaults) << spec.name;
    EXPECT_EQ(find_key(spec.name), &spec);
  }
  EXPECT_EQ(find_key("no_such_key"), nullptr);
}

TEST(Params, OutOfRangeValuesNameKeyValueAndRange) {
  Params p;
  auto err = set_number(p, "d_align", -0.2);
  ASSERT_TRUE(err);
  EXPECT_EQ(*err, "d_align = -0.2: must be > 0");
  err = set_number(p, "n_nodes", 4);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("n_nodes = 4"), std::string::npos);
  EXPECT_NE(err->find("[5, 10000000]"), std::string::npos);
  EXPECT_TRUE(set_number(p, "n_boids", 0));
  EXPECT_TRUE(set_number(p, "n_boids", 10.5));
  EXPECT_TRUE(set_number(p, "dt", 0));
  EXPECT_TRUE(set_number(p, "dt", std::nan("")));
  EXPECT_TRUE(set_number(p, "start", 1));
  EXPECT_EQ(p, Params{});  // rejected values leave p alone
}

TEST(Params, ChoicesAcceptTheirSpellingsOnly) {
  Params p;
  EXPECT_FALSE(set_choice(p, "start", "still"));
  EXPECT_EQ(p.start, Start::still);
  EXPECT_FALSE(set_choice(p, "integrator", "explicit_euler"));
  EXPECT_EQ(p.integrator, Integrator::explicit_euler);
  EXPECT_FALSE(set_choice(p, "pair_precision", "mixed"));
  EXPECT_EQ(p.pair_precision, PairPrecision::mixed);
  EXPECT_EQ(get_text(p, "pair_precision"), "mixed");
  EXPECT_TRUE(set_choice(p, "pair_precision", "single"));
  auto err = set_choice(p, "start", "spinning");
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("rotating|still"), std::string::npos);
  EXPECT_TRUE(set_choice(p, "d_align", "still"));
}

TEST(Params, ValidateChecksCrossKeyRules) {
  Params p;
  p.inner_radius = 0.95;
  auto err = validate(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("inner_radius"), std::string::npos);
  p = Params{};
  p.k_spring = -1;
  err = validate(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("k_spring = -1"), std::string::npos);
}

TEST(Params, StepCountMustFitComfortablyInSixtyFourBits) {
  Params p;
  p.dt = 1e-300;
  auto err = validate(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("t_max/dt"), std::string::npos) << *err;
  p.dt = 50.0 / 1e12;
  EXPECT_FALSE(validate(p));
}

TEST(Params, FixedDensityScalingIsTheIdentityAtTheReferenceSize) {
  const Params p;
  EXPECT_EQ(similar_at_fixed_density(p, 400), p);
  // At 4x the boids the loop is twice as large, so every length in units of R halves.
  const Params q = similar_at_fixed_density(p, 1600);
  EXPECT_EQ(q.n_nodes, 300);
  EXPECT_DOUBLE_EQ(q.d_repel, 0.05);
  EXPECT_DOUBLE_EQ(q.d_interact, 0.01);
  EXPECT_DOUBLE_EQ(q.dt, 0.0025);
  EXPECT_DOUBLE_EQ(q.mass_ratio, 5);
  // The spring rest length in the reference units stays 2 pi / 150.
  EXPECT_DOUBLE_EQ(2.0 / q.n_nodes, 1.0 / p.n_nodes);
}

}  // namespace
}  // namespace boidloop
