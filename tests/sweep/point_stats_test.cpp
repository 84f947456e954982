// The fractions of each label at a point: Wilson intervals against published values, fractions
// that sum to one, the majority label and the bistable mark.

#include "sweep/point_stats.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "analysis/classify.hpp"

namespace boidloop::sweep {
namespace {

ResultRow row(int point, int replica, const std::string& flock, const std::string& start = "",
              const std::string& status = "completed") {
  ResultRow r;
  r["point"] = point, r["replica"] = replica;
  if (!start.empty()) r["start"] = start;
  r["status"] = status;
  r["flock"] = status == "completed" ? nlohmann::json(flock) : nlohmann::json();
  for (const auto& c : point_columns()) r[c] = nullptr;
  return r;
}

TEST(PointStats, WilsonIntervalsOfKnownCases) {
  // Wilson (1927); e.g. Newcombe, Stat. Med. 17, 857 (1998), Table II: 81/263 -> 0.2553-0.3662,
  // 15/148 -> 0.0624-0.1605, 0/20 -> 0-0.1611, 1/29 -> 0.0061-0.1718.
  const Interval a = wilson_interval(81, 263);
  EXPECT_NEAR(a.lo, 0.2553, 5e-5);
  EXPECT_NEAR(a.hi, 0.3662, 5e-5);
  const Interval b = wilson_interval(15, 148);
  EXPECT_NEAR(b.lo, 0.0624, 5e-5);
  EXPECT_NEAR(b.hi, 0.1605, 5e-5);
  const Interval c = wilson_interval(0, 20);
  EXPECT_EQ(c.lo, 0.0);
  EXPECT_NEAR(c.hi, 0.1611, 5e-5);
  const Interval d = wilson_interval(1, 29);
  EXPECT_NEAR(d.lo, 0.0061, 5e-5);
  EXPECT_NEAR(d.hi, 0.1718, 5e-5);
  // Closed forms: 0 of n has hi = z²/(n + z²); n of n is its mirror; k = n/2 is symmetric.
  EXPECT_NEAR(wilson_interval(0, 4).hi, kZ95 * kZ95 / (4 + kZ95 * kZ95), 1e-15);
  EXPECT_EQ(wilson_interval(4, 4).hi, 1.0);
  EXPECT_NEAR(wilson_interval(4, 4).lo, 4 / (4 + kZ95 * kZ95), 1e-15);
  const Interval h = wilson_interval(5, 10);
  EXPECT_NEAR(h.lo + h.hi, 1.0, 1e-15);
}

TEST(PointStats, FractionsOfEveryPointSumToOne) {
  std::vector<ResultRow> rows{row(0, 0, "gas"),         row(0, 1, "gas"),
                              row(0, 2, "circulating"), row(0, 3, "x", "", "failed"),
                              row(1, 0, "bullet"),      row(1, 1, "sloshing"),
                              row(1, 2, "unclassified")};
  add_point_columns(rows);
  for (const ResultRow& r : rows) {
    double sum = 0;
    for (const auto& label : kFlockLabels) {
      const std::string f = "frac_" + std::string(label);
      sum += r[f].get<double>();
      EXPECT_LE(r[f + "_lo"].get<double>(), r[f].get<double>());
      EXPECT_GE(r[f + "_hi"].get<double>(), r[f].get<double>());
    }
    EXPECT_NEAR(sum, 1.0, 1e-15);
  }
  EXPECT_EQ(rows[0]["point_runs"], 3);  // the failed run has no label
  EXPECT_DOUBLE_EQ(rows[3]["frac_gas"].get<double>(), 2.0 / 3);
  EXPECT_DOUBLE_EQ(rows[0]["frac_gas_lo"].get<double>(), wilson_interval(2, 3).lo);
  EXPECT_EQ(rows[0]["majority"], "gas");
  EXPECT_EQ(rows[4]["point_runs"], 3);
  EXPECT_EQ(rows[4]["majority"], "bullet/sloshing/unclassified");
  EXPECT_EQ(rows[4]["bistable"], false);  // one start only
}

TEST(PointStats, StartsThatDisagreeMakeAPointBistable) {
  std::vector<ResultRow> rows{row(0, 0, "circulating", "rotating"),
                              row(0, 1, "circulating", "rotating"),
                              row(0, 2, "bullet", "still"),
                              row(0, 3, "bullet", "still"),
                              row(1, 0, "circulating", "rotating"),
                              row(1, 1, "bullet", "rotating"),
                              row(1, 2, "circulating", "still"),
                              row(1, 3, "bullet", "still"),
                              row(2, 0, "gas", "rotating"),
                              row(2, 1, "gas", "rotating"),
                              row(2, 2, "gas", "still"),
                              row(2, 3, "circulating", "still"),
                              row(3, 0, "gas", "rotating"),
                              row(3, 1, "gas", "still"),
                              row(3, 2, "gas", "still"),
                              row(3, 3, "sloshing", "still")};
  add_point_columns(rows);
  EXPECT_EQ(rows[0]["bistable"], true);
  EXPECT_EQ(rows[3]["bistable"], true);
  EXPECT_EQ(rows[0]["majority"], "circulating/bullet");
  EXPECT_EQ(rows[4]["bistable"], false);  // both starts split the same way
  EXPECT_EQ(rows[8]["bistable"], false);  // gas from one, a tie from the other: no majority
  EXPECT_DOUBLE_EQ(rows[8]["frac_gas"].get<double>(), 0.75);
  EXPECT_EQ(rows[12]["bistable"], false);  // gas from both
  EXPECT_EQ(rows[12]["majority"], "gas");
}

TEST(PointStats, APointWithoutCompletedRunsHasNoFractions) {
  std::vector<ResultRow> rows{row(0, 0, "", "", "failed")};
  add_point_columns(rows);
  EXPECT_EQ(rows[0]["point_runs"], 0);
  EXPECT_TRUE(rows[0]["frac_gas"].is_null());
  EXPECT_EQ(rows[0]["majority"], "");
  EXPECT_EQ(rows[0]["bistable"], false);
}

TEST(PointStats, MajorityLabel) {
  EXPECT_EQ(majority_label({0, 3, 1, 0, 0}), "circulating");
  EXPECT_EQ(majority_label({2, 0, 0, 2, 0}), "gas/sloshing");
  EXPECT_EQ(majority_label({0, 0, 0, 0, 0}), "");
}

}  // namespace
}  // namespace boidloop::sweep
