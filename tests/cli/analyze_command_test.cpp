// `boidloop analyze`: recomputing a run's analysis from its trajectory.

#include <gtest/gtest.h>

#include "cli_test_support.hpp"

namespace boidloop::cli {
namespace {

class AnalyzeCommand : public testing::CliTest {
 protected:
  void SetUp() override {
    testing::CliTest::SetUp();
    const auto r = run({"run", "--set", "t_max=12", "--set", "gsd_every=20", "--quiet", "--out",
                        path("run").string()});
    ASSERT_EQ(r.exit_code, 0) << r;
  }
};

TEST_F(AnalyzeCommand, RecomputesTheRunsClassificationFromItsTrajectory) {
  const auto r = run({"analyze", path("run").string()});
  ASSERT_EQ(r.exit_code, 0) << r;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("frames"), 121);  // steps 0, 20, ..., 2400
  const auto summary = read_json("run/summary.json");
  // The run classified its samples every 10 steps, analyze its frames every 20: the same label.
  EXPECT_EQ(j.at("classification").at("flock"),
            summary.at("analysis").at("classification").at("flock"));
  EXPECT_NEAR(j.at("window").at("t_end").get<double>(), 12.0, 1e-12);
  EXPECT_NEAR(j.at("window").at("t_start").get<double>(), 2.0, 1e-12);
  EXPECT_FALSE(std::filesystem::exists(path("run/analysis.json")));
}

TEST_F(AnalyzeCommand, OtherWindowAndThresholdsAndWrite) {
  const auto r = run({"analyze", path("run").string(), "--set", "window=4", "--set",
                      "circulating_tangential=5", "--write"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const auto j = read_json("run/analysis.json");
  EXPECT_NEAR(j.at("window").at("t_start").get<double>(), 8.0, 1e-12);
  // No flock circulates faster than 5 v0.
  EXPECT_NE(j.at("classification").at("flock"), "circulating");
  EXPECT_EQ(j.at("classification").at("thresholds").at("circulating_tangential"), 5.0);
}

TEST_F(AnalyzeCommand, RefusesModelKeysAndMissingRuns) {
  auto r = run({"analyze", path("run").string(), "--set", "d_align=0.5"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(testing::contains(r.err, "d_align")) << r;
  EXPECT_TRUE(testing::contains(r.err, "[model]")) << r;
  r = run({"analyze", path("nowhere").string()});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(testing::contains(r.err, "nowhere")) << r;
  r = run({"analyze", path("run").string(), "--set", "window=-1"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(testing::contains(r.err, "window = -1: must be in (0, 1e+09]")) << r;
}

}  // namespace
}  // namespace boidloop::cli
