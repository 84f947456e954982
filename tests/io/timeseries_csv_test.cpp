#include "io/timeseries_csv.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <sstream>
#include <string>
#include <vector>

#include "core/simulation.hpp"
#include "io_test_support.hpp"

namespace boidloop::io {
namespace {

using testing::csv_fields;
using testing::csv_number;

// A short default run's series: two samples of a real state.
TimeSeries series() {
  Params p;
  p.n_boids = 60;
  p.n_nodes = 50;
  Simulation sim(p);
  TimeSeries ts;
  ts.record(sim.state(), p.dt);
  sim.advance(7);
  ts.record(sim.state(), p.dt);
  return ts;
}

TEST(TimeseriesCsv, HeaderNamesOneColumnPerField) {
  const auto columns = csv_fields(timeseries_header());
  ASSERT_EQ(columns.size(), 23u);
  EXPECT_EQ(columns.front(), "step");
  EXPECT_EQ(columns[1], "t");
  EXPECT_EQ(columns[16], "dominant_relative");
  EXPECT_EQ(columns[17], "centroid_x");
  EXPECT_EQ(columns[19], "centroid_vx");
  EXPECT_EQ(columns.back(), "loop_crossed");
}

TEST(TimeseriesCsv, EveryRowHasTheHeadersColumnsAndReadsBackExactly) {
  const TimeSeries ts = series();
  std::stringstream in(timeseries_to_csv(ts));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, timeseries_header());
  for (const ClassifySample& s : ts.samples()) {
    ASSERT_TRUE(std::getline(in, line));
    const auto f = csv_fields(line);
    ASSERT_EQ(f.size(), 23u) << line;
    EXPECT_EQ(f[0], std::to_string(s.step));
    // Shortest round-trip text: the doubles come back to the bit.
    EXPECT_EQ(csv_number(f[1]), s.t);
    EXPECT_EQ(csv_number(f[2]), s.obs.mean_speed);
    EXPECT_EQ(csv_number(f[3]), s.obs.polarization);
    EXPECT_EQ(csv_number(f[7]), s.obs.dispersion);
    EXPECT_EQ(csv_number(f[8]), s.obs.perimeter);
    EXPECT_EQ(csv_number(f[9]), s.obs.area);
    EXPECT_EQ(f[12], std::to_string(s.obs.escaped));
    EXPECT_EQ(csv_number(f[13]), band_sum(s.modes, 3, 7));
    EXPECT_EQ(csv_number(f[14]), band_sum(s.modes, 10, 20));
    const DominantMode d = dominant_mode(s.modes, 2);
    EXPECT_EQ(f[15], std::to_string(d.m));
    EXPECT_EQ(csv_number(f[16]), d.relative);
    // The loop's motion: centroid, its velocity, the nodes' spin about it.
    const double motion[] = {s.modes.cx, s.modes.cy, s.obs.centroid_vx, s.obs.centroid_vy,
                             s.obs.node_spin};
    for (int k = 0; k < 5; ++k) EXPECT_EQ(csv_number(f[17 + k]), motion[k]) << "column " << 17 + k;
    EXPECT_EQ(f[22], std::to_string(s.obs.loop_crossed));
  }
  EXPECT_FALSE(std::getline(in, line)) << "an extra line: " << line;
}

// The header is built from the same list as the rows, so the two cannot disagree.
TEST(TimeseriesCsv, TheHeaderNamesTheSampleColumns) {
  const auto columns = csv_fields(timeseries_header());
  const auto values = sample_columns(ClassifySample{});
  ASSERT_EQ(columns.size(), values.size() + 2);
  for (std::size_t k = 0; k < values.size(); ++k) EXPECT_EQ(columns[k + 2], values[k].name);
}

// A count stays an integer however large: the shortest form of 100000.0 is "1e+05".
TEST(TimeseriesCsv, CountsAreWrittenAsIntegers) {
  TimeSeries ts;
  ClassifySample s;
  s.obs.escaped = 100000;
  ts.append(s);
  std::stringstream in(timeseries_to_csv(ts));
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  EXPECT_EQ(csv_fields(line)[12], "100000");
}

TEST(TimeseriesCsv, StepsAndTimesFollowTheSamples) {
  const TimeSeries ts = series();
  ASSERT_EQ(ts.samples().size(), 2u);
  EXPECT_EQ(ts.samples()[0].step, 0);
  EXPECT_EQ(ts.samples()[1].step, 7);
  EXPECT_EQ(ts.samples()[1].t, 7 * Params{}.dt);
}

TEST(TimeseriesCsv, AnEmptySeriesIsTheHeaderAlone) {
  EXPECT_EQ(timeseries_to_csv(TimeSeries{}), timeseries_header() + "\n");
}

}  // namespace
}  // namespace boidloop::io
