#include "cli/paper_soft_quarter.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace boidloop::cli {
namespace {

TEST(PaperSoftQuarter, AHalvesRowSplitsTheArcsAtAQuarterAndMeasuresTheCentroidsPath) {
  // 16 arcs: the first four are the soft quarter.
  std::vector<double> arcs(kSoftQuarterArcs, 1.0);
  for (int b = 0; b < 4; ++b) arcs[b] = 3.0;
  State s;
  s.resize(1, 4);
  s.nx = {1, 0, -1, 0}, s.ny = {0, 1, 0, -1};
  for (double& x : s.nx) x += 3;  // centroid (3, 0)
  const auto row = halves_row("soft", 2, 1.5, arcs, s, 0.0, 4.0);
  ASSERT_EQ(row.size(), 6u);
  EXPECT_EQ(row[0], "soft");
  EXPECT_EQ(row[1], "2");
  EXPECT_EQ(std::stod(row[3]), 3.0);  // rms of the soft arcs
  EXPECT_EQ(std::stod(row[4]), 1.0);  // rms of the others
  EXPECT_EQ(std::stod(row[5]), 5.0);  // from (0, 4) to (3, 0)
}

}  // namespace
}  // namespace boidloop::cli
