#include "cli/paper_fig3.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace boidloop::cli {
namespace {

// The rows of a table's text as cells.
std::vector<std::vector<std::string>> cells(const CsvTable& t) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(t.text());
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::istringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) row.push_back(cell);
    out.push_back(row);
  }
  return out;
}

// Eq. (24) written out in the paper's units (M_boids = v0 = R = 1): mu = M_nodes/(2 pi),
// T = 1/(2 pi), omega^2 = (alpha/mu) k^4 + T (1 - beta)/mu k^2, phase velocity omega/k.
double eq24(double mass_ratio, double alpha, double beta, double k) {
  const double mu = mass_ratio / (2 * std::numbers::pi), T = 1 / (2 * std::numbers::pi);
  return std::sqrt(alpha / mu * k * k * k * k + T * (1 - beta) / mu * k * k) / k;
}

TEST(PaperFig3, TheFiveSetsAndTwoBetasOfTheCaption) {
  const std::vector<Fig3Set> sets = fig3_sets();
  ASSERT_EQ(sets.size(), 5u);
  EXPECT_EQ(sets[0].mass_ratio, 3);
  EXPECT_EQ(sets[2].mass_ratio, 25);
  EXPECT_EQ(sets[3].alpha_bend, 1e-2);
  EXPECT_EQ(sets[4].alpha_bend, 1e-4);
  EXPECT_EQ(fig3_betas(), (std::vector<double>{0.0, 0.8}));
}

TEST(PaperFig3, EveryPointIsEq24) {
  const auto rows = cells(fig3_phase_velocity_table(50));
  ASSERT_EQ(rows.size(), 2u * 5u * 50u);
  for (const auto& r : rows) {
    const double beta = std::stod(r[0]), m = std::stod(r[1]), a = std::stod(r[2]);
    const double lambda = std::stod(r[3]), k = std::stod(r[4]), v = std::stod(r[5]);
    EXPECT_NEAR(k * lambda, 2 * std::numbers::pi, 1e-8);
    EXPECT_NEAR(v, eq24(m, a, beta, k), 1e-8 * v) << "beta " << beta << " m " << m << " k " << k;
  }
}

TEST(PaperFig3, WavelengthsSpanTheRangeEvenlyInLog) {
  const auto rows = cells(fig3_phase_velocity_table(3, 0.01, 1));
  EXPECT_NEAR(std::stod(rows[0][3]), 0.01, 1e-12);
  EXPECT_NEAR(std::stod(rows[1][3]), 0.1, 1e-12);
  EXPECT_NEAR(std::stod(rows[2][3]), 1, 1e-12);
}

// docs/model.md: k_crit R = 37.8 (lambda_crit = 0.166 R) at Table I with beta_swim = 0; and at the
// crossings the phase velocity is v0 and 0.75 v0.
TEST(PaperFig3, CrossingsAreWherePhaseVelocityIsV0AndThreeQuarters) {
  const auto rows = cells(fig3_crossing_table());
  ASSERT_EQ(rows.size(), 10u);
  EXPECT_NEAR(std::stod(rows[1][3]), 37.8, 0.05);  // beta 0, mass ratio 10, alpha 1e-3
  EXPECT_NEAR(std::stod(rows[1][4]), 0.166, 0.0005);
  for (const auto& r : rows) {
    const double beta = std::stod(r[0]), m = std::stod(r[1]), a = std::stod(r[2]);
    const double kc = std::stod(r[3]), l75 = std::stod(r[5]);
    EXPECT_NEAR(eq24(m, a, beta, kc), 1.0, 1e-9);
    EXPECT_NEAR(eq24(m, a, beta, 2 * std::numbers::pi / l75), 0.75, 1e-9);
  }
}

// The paper's reading of Fig. 3: heavier and softer boundaries carry slower waves, at every
// wavelength and both betas. Rows run beta, then set (caption order), then wavelength.
TEST(PaperFig3, HeavierAndSofterBoundariesAreSlower) {
  const int n = 20;
  const auto rows = cells(fig3_phase_velocity_table(n));
  auto v = [&](int beta, int set, int i) { return std::stod(rows[(beta * 5 + set) * n + i][5]); };
  for (int beta = 0; beta < 2; ++beta)
    for (int i = 0; i < n; ++i) {
      EXPECT_GT(v(beta, 0, i), v(beta, 1, i));  // mass ratio 3 > 10 > 25
      EXPECT_GT(v(beta, 1, i), v(beta, 2, i));
      EXPECT_GT(v(beta, 3, i), v(beta, 1, i));  // alpha_bend 1e-2 > 1e-3 > 1e-4
      EXPECT_GT(v(beta, 1, i), v(beta, 4, i));
    }
}

}  // namespace
}  // namespace boidloop::cli
