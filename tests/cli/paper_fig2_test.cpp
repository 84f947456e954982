#include "cli/paper_fig2.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace boidloop::cli {
namespace {

PresetRun grid_run(double y, double d_align, const std::string& flock) {
  PresetRun run;
  run.varied = {{"d_repel", y}, {"d_align", d_align}};
  run.record.flock = flock;
  run.record.boundary = "circle";
  run.record.numbers = {{"polarization", 0.9}, {"dispersion", 0.05}};
  run.record.dir = "d";
  return run;
}

TEST(PaperFig2, ThreePanels) {
  EXPECT_EQ(fig2_panels(), (std::vector<std::string>{"fig2a", "fig2b", "fig2c"}));
}

TEST(PaperFig2, XIsDAlignAndYTheOtherKey) {
  const CsvTable t = fig2_table("fig2a", {grid_run(0.04, 3.3, "bullet")});
  const std::string text = t.text();
  // A number the classification did not give is nan, not 0.
  EXPECT_EQ(text.substr(text.find('\n') + 1),
            "fig2a,d_align,d_repel,3.3,0.04,bullet,circle,0.9,0.05,nan,nan,d\n");
}

TEST(PaperFig2, PresetOfAnotherShapeIsRefused) {
  PresetRun run = grid_run(0.04, 0.2, "gas");
  std::swap(run.varied[0], run.varied[1]);
  EXPECT_THROW(fig2_table("fig2a", {run}), std::invalid_argument);
  run.varied.pop_back();
  EXPECT_THROW(fig2_table("fig2a", {run}), std::invalid_argument);
}

}  // namespace
}  // namespace boidloop::cli
