#include "cli/paper_fig1.hpp"

#include <gtest/gtest.h>

#include <string>

namespace boidloop::cli {
namespace {

TEST(PaperFig1, FiveRowsInTheOrderOfTableII) {
  EXPECT_EQ(fig1_series(), (std::vector<std::string>{"fig1a", "fig1b", "fig1c", "fig1d", "fig1e"}));
  EXPECT_EQ(fig1_row_title("fig1b"), "(b) alpha_bend, d_repel = 0.35");
  EXPECT_EQ(fig1_row_title("fig1c"), "(c) M_nodes/M_boids");
  EXPECT_EQ(fig1_row_title("other"), "other");
}

// Below a contrast of 0.5 the loop is smooth and its index is noise: 0.
TEST(PaperFig1, SmoothLoopHasNoCorrugationIndex) {
  EXPECT_EQ(corrugation_index({12, 0.49}), 0);
  EXPECT_EQ(corrugation_index({12, 0.5}), 12);
  EXPECT_EQ(corrugation_index({5, 2.0}), 5);
}

TEST(PaperFig1, TableHasOneRowPerRunWithItsValueAndLabels) {
  PresetRun run;
  run.index = 3;
  run.varied = {{"alpha_bend", 2.89e-4}};
  run.record.flock = "circulating";
  run.record.boundary = "sprocket";
  run.record.sprocket_m = 7;
  run.record.rotating = true;
  run.record.dominant_m = 7;
  run.record.curvature = {14, 1.5};
  run.record.dir = "runs/fig1a/p0003-r0";
  const CsvTable t = fig1_table({{"fig1a", {run}}});
  ASSERT_EQ(t.rows(), 1u);
  const std::string text = t.text();
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "series,i,key,value,flock,boundary,sprocket_m,rotating,dominant_m,"
            "dominant_relative,k_curv,c_curv,corrugation_k,band_3_7,band_10_20,dir");
  EXPECT_EQ(text.substr(text.find('\n') + 1),
            "fig1a,3,alpha_bend,0.000289,circulating,sprocket,7,1,7,0,14,1.5,14,0,0,"
            "runs/fig1a/p0003-r0\n");
}

}  // namespace
}  // namespace boidloop::cli
