#include "cli/state_diagram.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

namespace boidloop::cli {
namespace {

PresetRun grid_run(int index, int replica, double y, double d_align, const std::string& flock,
                   const std::string& start = "still") {
  PresetRun run;
  run.index = index, run.replica = replica;
  run.varied = {{"d_repel", y}, {"d_align", d_align}};
  run.record.status = "completed";
  run.record.flock = flock;
  run.record.boundary = "circle";
  run.record.params = {{"start", start}};
  run.record.numbers = {{"polarization", 0.9}, {"dispersion", 0.05}};
  run.record.dir = "d" + std::to_string(index);
  return run;
}

// The cells of the table's line `line` (1: the first row).
std::vector<std::string> cells(const CsvTable& t, int line) {
  std::istringstream in(t.text());
  std::string s;
  for (int i = 0; i <= line; ++i) std::getline(in, s);
  std::vector<std::string> out;
  std::istringstream row(s);
  while (std::getline(row, s, ',')) out.push_back(s);
  return out;
}

TEST(StateDiagram, OneRowPerPointWithItsLabelFractions) {
  const std::vector<PresetRun> runs{grid_run(0, 0, 0.04, 3.3, "bullet", "rotating"),
                                    grid_run(0, 1, 0.04, 3.3, "bullet", "rotating"),
                                    grid_run(0, 2, 0.04, 3.3, "bullet"),
                                    grid_run(0, 3, 0.04, 3.3, "sloshing")};
  const CsvTable t = diagram_table("fig2a", preset_points(runs));
  ASSERT_EQ(t.rows(), 1u);
  const auto header = cells(t, 0), row = cells(t, 1);
  ASSERT_EQ(header.size(), row.size());
  const auto at = [&](const std::string& column) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == column) return row[i];
    return std::string("(no column " + column + ")");
  };
  EXPECT_EQ(at("x"), "3.3");
  EXPECT_EQ(at("y"), "0.04");
  EXPECT_EQ(at("y_key"), "d_repel");
  EXPECT_EQ(at("runs"), "4");
  EXPECT_EQ(at("frac_bullet"), "0.75");
  EXPECT_EQ(at("frac_sloshing"), "0.25");
  EXPECT_EQ(at("frac_gas"), "0");
  EXPECT_EQ(at("frac_gas_lo"), "0");
  EXPECT_EQ(at("majority"), "bullet");
  EXPECT_EQ(at("bistable"), "0");  // bullet from rotating; the still runs tie, so no majority
  EXPECT_EQ(at("polarization"), "0.9");
  EXPECT_EQ(at("boid_tangential"), "nan");  // a number the classification did not give
  EXPECT_EQ(at("dir"), "d0");
}

TEST(StateDiagram, TransitionsAreTheChangesOfMajorityAlongDAlign) {
  const std::vector<PresetRun> runs{
      grid_run(0, 0, 0.1, 0.01, "gas"), grid_run(1, 0, 0.1, 0.2, "circulating"),
      grid_run(2, 0, 0.1, 1.3, "bullet"), grid_run(3, 0, 0.1, 0.5, "bullet")};
  const CsvTable t = diagram_transitions("fig2a", preset_points(runs));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(cells(t, 1), (std::vector<std::string>{"fig2a", "d_repel", "0.1", "gas", "circulating",
                                                   "0.01", "0.2", "20"}));
  EXPECT_EQ(cells(t, 2), (std::vector<std::string>{"fig2a", "d_repel", "0.1", "circulating",
                                                   "bullet", "0.2", "0.5", "2.5"}));
}

TEST(StateDiagram, PresetOfAnotherShapeIsRefused) {
  PresetRun run = grid_run(0, 0, 0.04, 0.2, "gas");
  std::swap(run.varied[0], run.varied[1]);
  EXPECT_THROW(check_diagram_shape("fig2a", {run}), std::invalid_argument);
  run.varied.pop_back();
  EXPECT_THROW(check_diagram_shape("fig2a", {run}), std::invalid_argument);
}

}  // namespace
}  // namespace boidloop::cli
