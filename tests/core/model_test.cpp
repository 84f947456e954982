#include "core/model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

namespace boidloop {
namespace {

std::map<std::string, Constraint> by_id(const Params& p, const LoopProfile& f = {}) {
  std::map<std::string, Constraint> m;
  for (const auto& c : check(p, f)) m.emplace(c.id, c);
  return m;
}

// The factors of `f` at s_i = i/n.
std::vector<double> along(int n, double (*f)(double)) {
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(f(static_cast<double>(i) / n));
  return out;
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

// The semi-implicit limit with damping, checked on the scheme itself: one node-like oscillator
// x'' = -w^2 x - gamma x' stepped as the integrator steps it decays just below the limit of
// stab-boundary's formula and grows just above it.
TEST(Model, DampedSemiImplicitLimitIsWhereTheSchemeTurnsUnstable) {
  Params p;  // its springs and bending give w^2; its damping gamma_damp
  p.gamma_damp = 300;
  const auto limit = by_id(p).at("stab-boundary").limit;
  const Model m = derive(p);
  const double w2 =
      4 * m.k_s / m.m_node + 16 * m.alpha_bend / (m.m_node * m.delta_s * m.delta_s * m.delta_s);
  const auto amplitude_after = [&](double dt) {
    double x = 1, v = 0;
    for (int k = 0; k < 5000; ++k) {
      v -= dt * (w2 * x + p.gamma_damp * v);
      x += dt * v;
    }
    return std::fabs(x) + std::fabs(v) * dt;
  };
  EXPECT_LT(amplitude_after(0.98 * limit), 1e-3);
  EXPECT_GT(amplitude_after(1.02 * limit), 1e3);
  // Without damping it is omega dt < 2.
  p.gamma_damp = 0;
  EXPECT_DOUBLE_EQ(by_id(p).at("stab-boundary").limit, 2 / std::sqrt(w2));
}

// gamma_damp = 1e5 once passed every check and blew up at step 63: u <- (1 - gamma dt) u.
TEST(Model, StrongDampingBreaksItsOwnLimit) {
  Params p;
  p.gamma_damp = 1e5;
  const auto c = by_id(p);
  EXPECT_FALSE(c.at("stab-damping").ok);
  EXPECT_EQ(c.at("stab-damping").severity, Severity::hard);
  EXPECT_DOUBLE_EQ(c.at("stab-damping").limit, 2e-5);
  EXPECT_NE(c.at("stab-damping").description.find("gamma_damp"), std::string::npos);
  EXPECT_LE(max_stable_dt(p), 2e-5);
}

TEST(Model, LargeDtBreaksAHardLimit) {
  Params p;
  p.dt = 0.01;
  const auto c = by_id(p);
  EXPECT_FALSE(c.at("stab-springs").ok);
  EXPECT_EQ(c.at("stab-springs").severity, Severity::hard);
}

// Cohesion relaxes v towards v0 c_hat like alignment: stiff at alpha_cohere dt >= 2.
TEST(Model, CohesionAddsItsRelaxationLimit) {
  Params p;
  EXPECT_TRUE(by_id(p).at("stab-cohere").ok);  // off: no limit
  p.alpha_cohere = 500;
  const auto c = by_id(p);
  EXPECT_FALSE(c.at("stab-cohere").ok);
  EXPECT_EQ(c.at("stab-cohere").severity, Severity::hard);
  EXPECT_DOUBLE_EQ(c.at("stab-cohere").limit, 2.0 / 500);
  EXPECT_LE(max_stable_dt(p), 2.0 / 500);
}

// Self-repulsion's contact stiffness f/d on the reduced mass of two nodes, m_node/2: a limit
// only where it is on (d_self_repel > 0).
TEST(Model, SelfRepulsionAddsItsContactLimit) {
  Params p;
  p.f_self_repel = 1e4;
  EXPECT_TRUE(by_id(p).at("stab-self-repel").ok);  // d_self_repel = 0: off, no limit
  EXPECT_FALSE(derive(p).self_repulsion());
  p.d_self_repel = 0.01;
  const auto c = by_id(p);
  const double omega = std::sqrt(1e4 / 0.01 / (0.5 * derive(p).m_node));
  EXPECT_TRUE(derive(p).self_repulsion());
  EXPECT_EQ(c.at("stab-self-repel").severity, Severity::hard);
  EXPECT_NEAR(c.at("stab-self-repel").limit, 2.0 / omega, 1e-15);
  EXPECT_FALSE(c.at("stab-self-repel").ok);  // 0.005 > 2/omega = 0.00037
  EXPECT_LE(max_stable_dt(p), 2.0 / omega);
  EXPECT_DOUBLE_EQ(derive(p).cut_self_repel(), 0.03);
}

// The grid's reach covers d_cohere only where cohesion is on.
TEST(Model, TheGridCutoffCoversCohesionOnlyWhenItIsOn) {
  Params p;
  p.d_cohere = 0.5;
  EXPECT_EQ(derive(p).cut_grid(), derive(p).cut_boid());
  p.alpha_cohere = 1;
  EXPECT_EQ(derive(p).cut_grid(), 0.5);
  p.d_cohere = 0.05;
  EXPECT_EQ(derive(p).cut_grid(), derive(p).cut_boid());
}

TEST(Model, AProfileScalesMassesToMeanOneAndFoldsAUniformOne) {
  Params p;
  p.mass_profile = p.alpha_bend_profile = "(given)";
  const LoopProfile f{std::vector<double>(150, 2.0),
                      along(150, [](double s) { return 3 + std::cos(2 * M_PI * s); }),
                      {}};
  const Model m = derive(p, f);
  ASSERT_TRUE(m.profiled());
  double sum = 0;
  for (double x : m.m_nodes) sum += x;
  EXPECT_NEAR(sum, p.mass_ratio, 1e-12);  // M_nodes, hence the mass ratio, is kept
  EXPECT_NEAR(m.m_nodes[0] / m.m_nodes[75], 4.0 / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.alpha_node[10], 2 * p.alpha_bend);  // uniform 2, folded in with the others
  EXPECT_DOUBLE_EQ(m.k_s_spring[10], m.k_s);
  EXPECT_NEAR(m.m_node_min(), m.m_node * 2.0 / 3.0, 1e-12);

  p.mass_profile = "";
  const Model folded = derive(p, LoopProfile{f.bend, {}, {}});
  EXPECT_FALSE(folded.profiled());
  EXPECT_DOUBLE_EQ(folded.alpha_bend, 2 * p.alpha_bend);
}

TEST(Model, StabilityUsesTheLightestNodeTheStiffestSpringAndTheLargestAlpha) {
  // A mass factor 1 + 0.5 cos 2 pi s: the lightest node has m_node/2, so the zig-zag spring mode
  // has omega = 2 sqrt(2 k_s/m_node) = 400 at Table I, and dt = 0.005 = 2/omega is on the limit.
  Params p;
  p.mass_profile = "1 + 0.5*cos(2*pi*s)";
  const LoopProfile light{
      {}, along(150, [](double s) { return 1 + 0.5 * std::cos(2 * M_PI * s); }), {}};
  const auto c = by_id(p, light);
  EXPECT_NEAR(c.at("stab-springs").limit, 0.005, 1e-12);
  EXPECT_FALSE(c.at("stab-boundary").ok);  // with bending and damping, below 0.005
  EXPECT_TRUE(by_id(Params{}).at("stab-springs").ok);

  Params q;
  q.k_spring_profile = "(given)";
  const LoopProfile stiff{{}, {}, along(150, [](double s) { return s < 0.5 ? 1.0 : 4.0; })};
  EXPECT_NEAR(by_id(q, stiff).at("stab-springs").limit,
              by_id(Params{}).at("stab-springs").limit / 2, 1e-12);

  Params r;
  r.alpha_bend_profile = "(given)";
  const LoopProfile bent{along(150, [](double s) { return s < 0.25 ? 0.1 : 9.0; }), {}, {}};
  EXPECT_NEAR(by_id(r, bent).at("stab-bending").limit, by_id(Params{}).at("stab-bending").limit / 3,
              1e-12);
  EXPECT_NEAR(by_id(r, bent).at("A5").limit, by_id(Params{}).at("A5").limit / 3, 1e-12);
}

}  // namespace
}  // namespace boidloop
