#include "core/model.hpp"

#include <gtest/gtest.h>

#include <map>

namespace boidloop {
namespace {

std::map<std::string, Constraint> by_id(const Params& p) {
  std::map<std::string, Constraint> m;
  for (const auto& c : check(p)) m.emplace(c.id, c);
  return m;
}

TEST(Model, DerivedQuantitiesMatchModelMd) {
  const Params p;
  const Model m = derive(p);
  EXPECT_DOUBLE_EQ(m.m_boid, 0.0025);
  EXPECT_NEAR(m.m_node, 0.066667, 1e-6);
  EXPECT_NEAR(m.delta_s, 0.0418879, 1e-7);
  EXPECT_NEAR(m.k_s, 1333.33, 0.01);
  EXPECT_NEAR(tension(p), 0.159155, 1e-6);
  EXPECT_NEAR(line_density(p), 1.59155, 1e-5);
  EXPECT_NEAR(compression_speed(p), 5.924, 1e-3);
}

TEST(Model, ConstraintsAtTableOne) {
  const auto c = by_id(Params{});
  EXPECT_NEAR(c.at("A3").limit, 0.00707, 1e-5);
  EXPECT_NEAR(c.at("A5").limit, 0.0700, 1e-4);
  EXPECT_NEAR(c.at("A6").limit, 0.02, 1e-12);
  EXPECT_NEAR(c.at("A8").value, 0.00285, 1e-5);
  EXPECT_NEAR(c.at("A9").value, 286, 0.5);
  EXPECT_NEAR(c.at("A9").limit, 1, 1e-12);
  EXPECT_NEAR(c.at("A10").value, 3, 1e-12);
  for (const char* id : {"A3", "A5", "A6", "A8", "A9"}) EXPECT_TRUE(c.at(id).ok) << id;
  // Table I itself breaks A10 and runs fine: a warning, not an error.
  EXPECT_FALSE(c.at("A10").ok);
  EXPECT_EQ(c.at("A10").severity, Severity::soft);
  for (const auto& [id, k] : c)
    if (k.severity == Severity::hard) {
      EXPECT_TRUE(k.ok) << id;
    }
}

TEST(Model, SemiImplicitSpringLimitIsA3) {
  // omega_max dt < 2 with omega_max = 2 sqrt(k_s/m_node) is exactly dt < sqrt(m_node/k_s).
  const auto c = by_id(Params{});
  EXPECT_DOUBLE_EQ(c.at("stab-springs").limit, c.at("A3").limit);
  EXPECT_LT(c.at("stab-boundary").limit, c.at("stab-springs").limit);
  EXPECT_NEAR(max_stable_dt(Params{}), c.at("stab-boundary").limit, 1e-15);
}

TEST(Model, ExplicitEulerIsReportedUnstableAtTableOne) {
  Params p;
  p.integrator = Integrator::explicit_euler;
  const auto c = by_id(p);
  EXPECT_FALSE(c.at("stab-springs").ok);
  EXPECT_FALSE(c.at("stab-boundary").ok);
  EXPECT_LT(max_stable_dt(p), 1e-5);
  // Undamped, explicit Euler grows at every dt.
  p.gamma_damp = 0;
  EXPECT_EQ(max_stable_dt(p), 0);
}

TEST(Model, LargeDtBreaksAHardLimit) {
  Params p;
  p.dt = 0.01;
  const auto c = by_id(p);
  EXPECT_FALSE(c.at("stab-springs").ok);
  EXPECT_EQ(c.at("stab-springs").severity, Severity::hard);
}

}  // namespace
}  // namespace boidloop
