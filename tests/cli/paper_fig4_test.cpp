#include "cli/paper_fig4.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

namespace boidloop::cli {
namespace {

PresetRun fig4_run(double mass_ratio, double alpha_bend) {
  PresetRun run;
  run.index = 1;
  run.record.params = {{"mass_ratio", mass_ratio}, {"alpha_bend", alpha_bend}};
  run.record.growth_3_7 = {true, 0.2, 0.01, 2, 12, ""};
  run.record.growth_10_20 = {false, std::nan(""), std::nan(""), 0, 0, "no rise"};
  return run;
}

std::vector<std::string> line(const CsvTable& t, int i) {
  std::istringstream in(t.text());
  std::string l;
  for (int k = 0; k <= i; ++k) std::getline(in, l);
  std::getline(in, l);
  std::vector<std::string> cells;
  std::istringstream ls(l);
  std::string c;
  while (std::getline(ls, c, ',')) cells.push_back(c);
  return cells;
}

// The paper: gamma t_R ~ 0.2 at mass ratio 10, alpha_bend 1e-3, through Eq. (31) (gamma =
// 2 delta_lag at these values), gives delta_lag ~ 0.1.
TEST(PaperFig4, GrowthOfPointTwoAtTheDefaultImpliesALagOfPointOne) {
  const CsvTable t = fig4_growth_table({fig4_run(10, 1e-3)});
  ASSERT_EQ(t.rows(), 2u);
  const auto a = line(t, 0), b = line(t, 1);
  EXPECT_EQ(a[3], "3_7");
  EXPECT_EQ(a[4], "1");
  EXPECT_NEAR(std::stod(a[9]), 0.1, 1e-12);   // delta_lag
  EXPECT_NEAR(std::stod(a[10]), 0.2, 1e-12);  // Eq. (31) at delta_lag = 0.1
  EXPECT_EQ(b[3], "10_20");
  EXPECT_EQ(b[4], "0");
  EXPECT_EQ(b[9], "nan");
  EXPECT_EQ(b[11], "\"no rise\"");
}

TEST(PaperFig4, BandSumsAreLogged) {
  const BandSeries s{{0, 1}, {1, std::exp(-2.0)}, {0, 1}};
  const CsvTable t = fig4_band_table({fig4_run(3, 1e-3)}, {s});
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(line(t, 1)[4], "-2");
  EXPECT_EQ(line(t, 0)[5], "-inf");  // a band sum of 0
}

}  // namespace
}  // namespace boidloop::cli
