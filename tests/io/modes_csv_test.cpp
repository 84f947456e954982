#include "io/modes_csv.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/simulation.hpp"
#include "io/state_csv.hpp"
#include "io_test_support.hpp"

namespace boidloop::io {
namespace {

using testing::csv_fields;
using testing::csv_number;

TEST(ModesCsv, HeaderNamesEveryMode) {
  EXPECT_EQ(modes_header(2), "step,t,loop_rotation,re_1,im_1,re_2,im_2");
}

TEST(ModesCsv, RowsHoldTheModesBitForBit) {
  Params p;
  p.n_boids = 60;
  p.n_nodes = 50;
  Simulation sim(p);
  sim.advance(20);
  ModeSeries ms(5);
  ms.record(sim.state(), p.dt);
  const std::string csv = modes_to_csv(ms);
  std::stringstream in(csv);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  const std::vector<std::string> f = csv_fields(row);
  ASSERT_EQ(f.size(), 3u + 2 * 5);
  EXPECT_EQ(f[0], "20");
  EXPECT_EQ(csv_number(f[1]), 20 * p.dt);
  EXPECT_EQ(csv_number(f[2]), ms.samples()[0].rotation);
  for (int m = 1; m <= 5; ++m) {
    EXPECT_EQ(csv_number(f[1 + 2 * m]), ms.samples()[0].c[m].real()) << m;
    EXPECT_EQ(csv_number(f[2 + 2 * m]), ms.samples()[0].c[m].imag()) << m;
  }
  EXPECT_FALSE(std::getline(in, row));
}

TEST(ModesCsv, ReadsBackWhatItWrote) {
  ModeSeries ms(3);
  for (int j = 0; j < 4; ++j) {
    ModeVector c(4, 1.0);
    for (int m = 1; m <= 3; ++m) c[m] = {0.1 * m + j, -1e-17 * m * j};
    ms.append({10 * j, 0.05 * j, 1e-3 * j, c});
  }
  const auto path = std::filesystem::temp_directory_path() / "boidloop_modes_csv_back.csv";
  std::ofstream(path) << modes_to_csv(ms);
  const ModeSeries back = read_modes_csv(path.string());
  ASSERT_EQ(back.m_max(), 3);
  ASSERT_EQ(back.samples().size(), 4u);
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(back.samples()[j].step, 10 * j);
    EXPECT_EQ(back.samples()[j].rotation, ms.samples()[j].rotation);
    EXPECT_EQ(back.samples()[j].c, ms.samples()[j].c);
  }
  std::filesystem::remove(path);
}

TEST(ModesCsv, ABadCellNamesTheFileAndLine) {
  const auto path = std::filesystem::temp_directory_path() / "boidloop_modes_csv_bad.csv";
  std::ofstream(path) << modes_header(1) << "\n0,0,0,1,2\n10,0.05,x,1,2\n";
  try {
    read_modes_csv(path.string());
    FAIL() << "no error";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(":3: 'x' is not a number"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "step,t\n";
  EXPECT_THROW(read_modes_csv(path.string()), FormatError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace boidloop::io
