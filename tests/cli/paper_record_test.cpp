#include "cli/paper_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "cli/cli_test_support.hpp"
#include "io/state_csv.hpp"

namespace boidloop::cli {
namespace {

using testing::CliTest;
using testing::contains;

// A loop of 150 nodes with a k = 9 ripple and one boid.
State rippled_loop() {
  State s;
  s.resize(1, 150);
  for (int i = 0; i < 150; ++i) {
    const double th = 2 * std::numbers::pi * i / 150;
    const double r = 1 + 0.01 * std::cos(9 * th);
    s.nx[i] = r * std::cos(th), s.ny[i] = r * std::sin(th);
  }
  return s;
}

nlohmann::json summary() {
  nlohmann::json growth = {{"growth", true}, {"gamma_tR", 0.21}, {"gamma_err", 0.02},
                           {"t_start", 3.0}, {"t_end", 14.0},    {"reason", ""}};
  return {{"status", "completed"},
          {"message", ""},
          {"params", {{"mass_ratio", 10.0}, {"alpha_bend", 1e-3}}},
          {"analysis",
           {{"band_3_7", 0.05},
            {"band_10_20", nullptr},
            {"classification",
             {{"flock", "circulating"},
              {"boundary", "sprocket"},
              {"sprocket_m", 9},
              {"boundary_rotating", true},
              {"numbers", {{"polarization", 0.1}}}}},
            {"dominant_mode", {{"m", 9}, {"relative", 0.08}}},
            {"growth_3_7", growth},
            {"growth_10_20",
             {{"growth", false}, {"gamma_tR", nullptr}, {"reason", "no rise above noise"}}}}}};
}

class PaperRecord : public CliTest {
 protected:
  void write_run(const nlohmann::json& j) {
    write("run/summary.json", j.dump());
    write("run/final_state.csv", io::state_to_csv(rippled_loop()));
  }
  std::string error_of_reading() {
    try {
      read_run_record(path("run"));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "(no error)";
  }
};

TEST_F(PaperRecord, ReadsLabelsNumbersFitsAndTheCorrugation) {
  write_run(summary());
  const RunRecord r = read_run_record(path("run"));
  EXPECT_EQ(r.flock, "circulating");
  EXPECT_EQ(r.boundary, "sprocket");
  EXPECT_EQ(r.sprocket_m, 9);
  EXPECT_TRUE(r.rotating);
  EXPECT_EQ(r.dominant_m, 9);
  EXPECT_EQ(r.param("mass_ratio"), 10.0);
  EXPECT_EQ(r.band_3_7, 0.05);
  EXPECT_TRUE(std::isnan(r.band_10_20));  // null in summary.json
  EXPECT_TRUE(r.growth_3_7.growth);
  EXPECT_EQ(r.growth_3_7.gamma, 0.21);
  EXPECT_EQ(r.growth_3_7.t_end, 14.0);
  EXPECT_FALSE(r.growth_10_20.growth);
  EXPECT_TRUE(std::isnan(r.growth_10_20.gamma));
  EXPECT_EQ(r.growth_10_20.reason, "no rise above noise");
  EXPECT_EQ(r.curvature.k, 9);
}

TEST_F(PaperRecord, MissingFieldIsNamedWithTheFile) {
  nlohmann::json j = summary();
  j["analysis"]["classification"].erase("flock");
  write_run(j);
  const std::string e = error_of_reading();
  EXPECT_TRUE(contains(e, "summary.json: no analysis.classification.flock")) << e;
  EXPECT_THROW(read_run_record(path("run")).param("n_boids"), std::runtime_error);
}

TEST_F(PaperRecord, FailedRunIsRefusedWithItsMessage) {
  nlohmann::json j = summary();
  j["status"] = "failed";
  j["message"] = "non-finite state at step 120";
  write_run(j);
  const std::string e = error_of_reading();
  EXPECT_TRUE(contains(e, "the run failed: non-finite state at step 120")) << e;
}

TEST_F(PaperRecord, UnfinishedRunSaysSo) {
  const std::string e = error_of_reading();
  EXPECT_TRUE(contains(e, "cannot open (is the run finished?)")) << e;
}

TEST_F(PaperRecord, BandSeriesComesFromTheTimeseries) {
  write("run/timeseries.csv", "t,x,band_3_7,band_10_20\n0,9,0.1,0.01\n0.05,9,0.2,0.02\n");
  const BandSeries s = read_band_series(path("run"));
  EXPECT_EQ(s.t, (std::vector<double>{0, 0.05}));
  EXPECT_EQ(s.band_3_7, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(s.band_10_20, (std::vector<double>{0.01, 0.02}));
}

}  // namespace
}  // namespace boidloop::cli
