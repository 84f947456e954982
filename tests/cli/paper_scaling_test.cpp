#include "cli/paper_scaling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace boidloop::cli {
namespace {

sweep::Bracket bracket(double row, double lo, double hi, const char* below, const char* above) {
  return {{row}, lo, hi, below, above};
}

TEST(PaperScaling, TheFirstChangeOfEachRowFromGasOrToBullet) {
  const std::vector<sweep::Bracket> b{bracket(100, 0.02, 0.025, "gas", "circulating"),
                                      bracket(100, 0.5, 0.6, "circulating", "bullet"),
                                      bracket(200, 0.01, 0.012, "gas", "gas/circulating"),
                                      bracket(200, 0.012, 0.015, "gas/circulating", "gas"),
                                      bracket(200, 0.015, 0.018, "gas", "circulating"),
                                      bracket(400, 0.3, 0.35, "sloshing", "bullet")};
  const auto gas = scaling_points(b, "gas", "");
  ASSERT_EQ(gas.size(), 2u);
  EXPECT_EQ(gas[0].value, 100);
  EXPECT_EQ(gas[0].lo, 0.02);
  EXPECT_EQ(gas[1].value, 200);
  EXPECT_EQ(gas[1].hi, 0.012);  // the first change from gas in the row
  const auto bullet = scaling_points(b, "", "bullet");
  ASSERT_EQ(bullet.size(), 2u);
  EXPECT_EQ(bullet[1].value, 400);
  EXPECT_EQ(bullet[1].hi, 0.35);
}

TEST(PaperScaling, TheFitSaysWhetherItsIntervalHoldsThePapersExponent) {
  std::vector<double> x, lo, hi;
  for (double n = 50; n <= 3200; n *= 2)
    x.push_back(n), lo.push_back(0.2 / std::sqrt(n)), hi.push_back(0.25 / std::sqrt(n));
  const PowerLawFit f = fit_power_law(x, lo, hi);
  CsvTable t({"kind", "key", "n", "exponent", "exponent_err", "exponent_lo", "exponent_hi",
              "prefactor", "chi2", "paper_exponent", "contains_paper", "reason"});
  add_fit_row(t, "gas_circulating", "n_boids", f, -0.5);
  add_fit_row(t, "gas_circulating", "n_boids", f, -1.0);
  add_fit_row(t, "circulating_bullet", "mass_ratio", f, std::nan(""));
  add_fit_row(t, "x", "y",
              fit_power_law(std::vector<double>{1}, std::vector<double>{1}, std::vector<double>{1}),
              -0.5);
  const std::string text = t.text();
  EXPECT_NE(text.find("gas_circulating,n_boids,7,-0.5,"), std::string::npos) << text;
  EXPECT_NE(text.find(",-0.5,1,\n"), std::string::npos) << text;
  EXPECT_NE(text.find(",-1,0,\n"), std::string::npos) << text;
  EXPECT_NE(text.find(",nan,,\n"), std::string::npos) << text;
  EXPECT_NE(text.find("x,y,1,nan,nan,nan,nan,nan,nan,-0.5,,fewer than 3 points\n"),
            std::string::npos)
      << text;
}

TEST(PaperScaling, RowsOfTheTransitionsTable) {
  CsvTable t({"kind", "key", "value", "d_align_lo", "d_align_hi"});
  add_scaling_rows(t, "gas_circulating", "n_boids", {{50, 0.04, 0.05}, {100, 0.03, 0.035}});
  EXPECT_EQ(t.text(),
            "kind,key,value,d_align_lo,d_align_hi\ngas_circulating,n_boids,50,0.04,0.05\n"
            "gas_circulating,n_boids,100,0.03,0.035\n");
}

}  // namespace
}  // namespace boidloop::cli
