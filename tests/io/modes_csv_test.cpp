#include "io/modes_csv.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <sstream>
#include <string>
#include <vector>

#include "core/simulation.hpp"

namespace boidloop::io {
namespace {

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  return fields;
}

double number(const std::string& text) {
  double v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  EXPECT_EQ(r.ec, std::errc()) << text;
  return v;
}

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
  const std::vector<std::string> f = fields_of(row);
  ASSERT_EQ(f.size(), 3u + 2 * 5);
  EXPECT_EQ(f[0], "20");
  EXPECT_EQ(number(f[1]), 20 * p.dt);
  EXPECT_EQ(number(f[2]), ms.samples()[0].rotation);
  for (int m = 1; m <= 5; ++m) {
    EXPECT_EQ(number(f[1 + 2 * m]), ms.samples()[0].c[m].real()) << m;
    EXPECT_EQ(number(f[2 + 2 * m]), ms.samples()[0].c[m].imag()) << m;
  }
  EXPECT_FALSE(std::getline(in, row));
}

}  // namespace
}  // namespace boidloop::io
