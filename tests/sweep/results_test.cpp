// Results rows: the columns of a sweep, values taken from summary.json, and the CSV and JSON lines.

#include "sweep/results.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "io/summary.hpp"

namespace boidloop::sweep {
namespace {

const char* kSpec =
    "[vary.n_boids]\nvalues = [10, 20]\n[derived]\nd_repel = \"0.1 * sqrt(n_boids / 400)\"\n";

struct Fixture {
  SweepSpec spec = parse_sweep_spec(kSpec, "s.toml");
  std::vector<RunPoint> runs = expand(spec);
};

// A summary.json as a run writes it, reduced to what the columns read.
nlohmann::json summary_of(const RunPoint& r) {
  nlohmann::json s;
  s["status"] = "completed";
  s["message"] = "";
  s["params"] = io::params_json(r.params);
  s["steps"] = 200;
  s["t"] = 1.0;
  s["wall_seconds"] = 0.25;
  s["analysis"]["classification"] = {{"flock", "bullet"},
                                     {"boundary", "sprocket"},
                                     {"sprocket_m", 5},
                                     {"boundary_rotating", false},
                                     {"numbers", {{"polarization", 0.9}}}};
  s["analysis"]["averages"] = {{"mean_speed", 1.01}};
  s["analysis"]["dominant_mode"] = {{"m", 5}, {"amplitude_over_R", 0.03}};
  s["analysis"]["growth_3_7"] = {{"gamma_tR", 0.2}, {"gamma_err", 0.01}};
  return s;
}

TEST(SweepResults, ColumnsStartWithThePointsKeys) {
  const Fixture f;
  const auto cols = result_columns(f.spec);
  ASSERT_GE(cols.size(), 8u);
  EXPECT_EQ(cols[0], "point");
  EXPECT_EQ(cols[1], "replica");
  EXPECT_EQ(cols[2], "dir");
  EXPECT_EQ(cols[3], "seed");
  EXPECT_EQ(cols[4], "n_boids");
  EXPECT_EQ(cols[5], "d_repel");
  EXPECT_EQ(cols[6], "status");
  EXPECT_EQ(cols.back(), "wall_s");
  EXPECT_EQ(cols[cols.size() - 4], "bistable");
  EXPECT_EQ(std::find(cols.begin(), cols.end(), "start"), cols.end());  // no [sweep] starts
  for (const char* c : {"flock", "boundary", "class_polarization", "polarization", "dominant_m",
                        "gamma_3_7", "gamma_10_20", "mean_speed"})
    EXPECT_NE(std::find(cols.begin(), cols.end(), c), cols.end()) << c;
}

TEST(SweepResults, StartsAddTheStartColumn) {
  const SweepSpec spec = parse_sweep_spec(
      "[sweep]\nstarts = [\"still\", \"rotating\"]\n[vary.n_boids]\n"
      "values = [10]\n",
      "s.toml");
  const auto cols = result_columns(spec);
  ASSERT_GE(cols.size(), 6u);
  EXPECT_EQ(cols[4], "start");
  EXPECT_EQ(cols[5], "n_boids");
  const auto runs = expand(spec);
  EXPECT_EQ(result_row(spec, runs[0], summary_of(runs[0]))["start"], "still");
  EXPECT_EQ(failed_row(spec, runs[1], "x")["start"], "rotating");
  EXPECT_TRUE(result_row(spec, runs[0], summary_of(runs[0]))["frac_gas"].is_null());
}

TEST(SweepResults, RowFromSummary) {
  const Fixture f;
  const RunPoint& r = f.runs[1];
  const ResultRow row = result_row(f.spec, r, summary_of(r));
  EXPECT_EQ(row["point"], 1);
  EXPECT_EQ(row["replica"], 0);
  EXPECT_EQ(row["dir"], "p0001-r0");
  EXPECT_EQ(row["seed"], r.params.seed);
  EXPECT_EQ(row["n_boids"], 20);
  EXPECT_DOUBLE_EQ(row["d_repel"].get<double>(), r.params.d_repel);
  EXPECT_EQ(row["flock"], "bullet");
  EXPECT_EQ(row["boundary"], "sprocket");
  EXPECT_EQ(row["sprocket_m"], 5);
  EXPECT_DOUBLE_EQ(row["class_polarization"].get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(row["gamma_3_7"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(row["wall_s"].get<double>(), 0.25);
  EXPECT_TRUE(row["gamma_10_20"].is_null());  // absent in the summary: undefined, not 0
  // One value per column, in column order.
  const auto cols = result_columns(f.spec);
  ASSERT_EQ(row.size(), cols.size());
  std::size_t i = 0;
  for (const auto& [k, v] : row.items()) EXPECT_EQ(k, cols[i++]);
}

TEST(SweepResults, FailedRowKeepsThePointAndTheReason) {
  const Fixture f;
  const ResultRow row = failed_row(f.spec, f.runs[0], "cannot write out/p0000-r0/final.png");
  EXPECT_EQ(row["status"], "failed");
  EXPECT_EQ(row["message"], "cannot write out/p0000-r0/final.png");
  EXPECT_EQ(row["n_boids"], 10);
  EXPECT_TRUE(row["flock"].is_null());
  EXPECT_EQ(row.size(), result_columns(f.spec).size());
}

TEST(SweepResults, CsvLineQuotesAndStaysOnOneLine) {
  const Fixture f;
  ResultRow row = failed_row(f.spec, f.runs[0], "boid 3: vx = nan,\nat \"step\" 9");
  const std::string line = csv_line(row);
  EXPECT_EQ(line.back(), '\n');
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1);
  EXPECT_NE(line.find(",\"boid 3: vx = nan, at \"\"step\"\" 9\","), std::string::npos) << line;
  EXPECT_EQ(line.rfind("0,0,p0000-r0,", 0), 0u) << line;
  // Empty cells for undefined values, as many cells as columns (one comma is in the message).
  const std::string header = csv_header(f.spec);
  EXPECT_EQ(std::count(line.begin(), line.end(), ','),
            std::count(header.begin(), header.end(), ',') + 1);
}

TEST(SweepResults, HeaderAndJsonLine) {
  const Fixture f;
  EXPECT_EQ(csv_header(f.spec).rfind("point,replica,dir,seed,n_boids,d_repel,status,message,", 0),
            0u);
  const ResultRow row = result_row(f.spec, f.runs[0], summary_of(f.runs[0]));
  const std::string j = jsonl_line(row);
  EXPECT_EQ(j.back(), '\n');
  EXPECT_EQ(std::count(j.begin(), j.end(), '\n'), 1);
  EXPECT_EQ(nlohmann::ordered_json::parse(j), row);
}

}  // namespace
}  // namespace boidloop::sweep
