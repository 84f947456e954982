#include "io/frame_log.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "core/simulation.hpp"
#include "io/timeseries_csv.hpp"
#include "io_test_support.hpp"

namespace boidloop::io {
namespace {

using testing::csv_fields;
using testing::csv_number;

// A sample of a real state a few steps in, and its modes.
struct Sampled {
  ClassifySample sample;
  ModeSample modes;
};

Sampled sampled() {
  Params p;
  p.n_boids = 60;
  p.n_nodes = 50;
  Simulation sim(p);
  sim.advance(9);
  ModeSeries ms(6);
  ms.record(sim.state(), p.dt);
  return {make_sample(sim.state(), 9 * p.dt), ms.samples().back()};
}

// A frame's log is timeseries.csv's row: the same names in the same order, the same values.
TEST(FrameLog, LogsEveryColumnOfTheTimeSeriesThenTheModes) {
  const Sampled s = sampled();
  const GsdLog log = frame_log(s.sample, s.modes);
  const auto header = csv_fields(timeseries_header());
  ASSERT_EQ(header.size(), 23u);
  ASSERT_EQ(log.size(), 21u + 1 + 2 * 6);
  TimeSeries ts;
  ts.append(s.sample);
  std::stringstream csv(timeseries_to_csv(ts));
  std::string line;
  std::getline(csv, line);
  std::getline(csv, line);
  const auto row = csv_fields(line);
  for (std::size_t k = 0; k < 21; ++k) {
    EXPECT_EQ(log[k].first, header[k + 2]);
    EXPECT_EQ(log[k].second, csv_number(row[k + 2])) << log[k].first;
  }
  EXPECT_EQ(log[21], (std::pair<std::string, double>{"modes/loop_rotation", s.modes.rotation}));
  for (int m = 1; m <= 6; ++m) {
    const std::size_t k = 22 + 2 * static_cast<std::size_t>(m - 1);
    EXPECT_EQ(log[k].first, "modes/re_" + std::to_string(m));
    EXPECT_EQ(log[k].second, s.modes.c[m].real());
    EXPECT_EQ(log[k + 1].first, "modes/im_" + std::to_string(m));
    EXPECT_EQ(log[k + 1].second, s.modes.c[m].imag());
  }
}

// Every name is one a GSD frame takes (GsdWriter refuses reserved, empty or repeated names).
TEST(FrameLog, AFrameTakesTheLog) {
  const Sampled s = sampled();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("boidloop_frame_log_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "t.gsd").string();
  {
    GsdWriter w(path);
    State st;
    st.resize(2, 3);
    EXPECT_NO_THROW(w.write_frame(st, 0.0, frame_log(s.sample, s.modes)));
  }
  EXPECT_EQ(GsdReader(path).read_frame(0).log, frame_log(s.sample, s.modes));
  std::filesystem::remove_all(dir);
}

// A trajectory continued from frames that logged fewer names goes on with those names alone; a
// new one gets the whole log.
TEST(FrameLog, TheNextFrameOfAFileKeepsToTheNamesOfItsFirst) {
  const Sampled s = sampled();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("boidloop_frame_log_next_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "t.gsd").string();
  State st;
  st.resize(2, 3);
  {
    GsdWriter w(path);
    EXPECT_EQ(frame_log(s.sample, s.modes, w), frame_log(s.sample, s.modes));
    w.write_frame(st, 0.0, {{"polarization", 0.5}, {"modes/loop_rotation", 0.1}});
    const GsdLog next = frame_log(s.sample, s.modes, w);
    ASSERT_EQ(next.size(), 2u);
    EXPECT_EQ(next[0], (std::pair<std::string, double>{"polarization", s.sample.obs.polarization}));
    EXPECT_EQ(next[1].first, "modes/loop_rotation");
    EXPECT_NO_THROW(w.write_frame(st, 0.1, next));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace boidloop::io
