#include "io/trajectory_log.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "analysis/observables.hpp"
#include "core/simulation.hpp"
#include "io/timeseries_csv.hpp"
#include "io_test_support.hpp"

namespace boidloop::io {
namespace {

using testing::csv_fields;

struct Logged {
  Observables obs;
  ModeSample modes;
};

Logged logged_state(int m_max) {
  Params p;
  p.n_boids = 60;
  p.n_nodes = 50;
  Simulation sim(p);
  sim.advance(30);
  ModeSeries ms(m_max);
  ms.record(sim.state(), p.dt);
  return {observe(sim.state(), ObserveOptions{p.border_band}), ms.samples()[0]};
}

TEST(TrajectoryLog, ObservablesCarryTheirTimeseriesNamesAndValues) {
  const Logged l = logged_state(3);
  const GsdLog log = trajectory_log(l.obs, l.modes, false);
  ASSERT_EQ(log.size(), 7u);
  const std::vector<std::string> columns = csv_fields(timeseries_header());
  for (const auto& [name, value] : log)
    EXPECT_NE(std::find(columns.begin(), columns.end(), name), columns.end()) << name;
  EXPECT_EQ(log[0].first, "mean_speed");
  EXPECT_EQ(log[0].second, l.obs.mean_speed);
  EXPECT_EQ(log[1].second, l.obs.polarization);
  EXPECT_EQ(log[5].first, "area");
  EXPECT_EQ(log[5].second, l.obs.area);
  EXPECT_EQ(log[6].second, static_cast<double>(l.obs.escaped));
}

TEST(TrajectoryLog, ModesFollowAsRealAndImaginaryParts) {
  const Logged l = logged_state(3);
  const GsdLog log = trajectory_log(l.obs, l.modes);
  ASSERT_EQ(log.size(), 7u + 1 + 2 * 3);
  EXPECT_EQ(log[7].first, kTrajectoryModeLogFirst);
  EXPECT_EQ(log[7].second, l.modes.rotation);
  for (int m = 1; m <= 3; ++m) {
    EXPECT_EQ(log[6 + 2 * m].first, "modes/re_" + std::to_string(m));
    EXPECT_EQ(log[6 + 2 * m].second, l.modes.c[m].real());
    EXPECT_EQ(log[7 + 2 * m].first, "modes/im_" + std::to_string(m));
    EXPECT_EQ(log[7 + 2 * m].second, l.modes.c[m].imag());
  }
}

class TrajectoryLogFile : public testing::TempDirTest {};

TEST_F(TrajectoryLogFile, IsAValidLogOfAGsdFrame) {
  const Logged l = logged_state(40);
  const GsdLog log = trajectory_log(l.obs, l.modes);
  Params p;
  p.n_boids = 10;
  p.n_nodes = 20;
  const std::string path = (dir_ / "t.gsd").string();
  {
    GsdWriter w(path);
    w.write_frame(Simulation(p).state(), 0.0, log);
  }
  EXPECT_EQ(GsdReader(path).read_frame(0).log, log);
}

}  // namespace
}  // namespace boidloop::io
