#include "io/state_csv.hpp"

#include <gtest/gtest.h>

#include "io_test_support.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"

namespace boidloop::io {
namespace {

namespace fs = std::filesystem;

using testing::Contains;

std::string csv_error(std::string_view text) {
  try {
    parse_state_csv(text, "state.csv");
  } catch (const FormatError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

// Every finite double is equally likely to be any bit pattern, subnormals included.
double random_finite(std::mt19937_64& rng) {
  while (true) {
    const double v = std::bit_cast<double>(rng());
    if (std::isfinite(v)) return v;
  }
}

State random_state(int n_boids, int n_nodes, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  State s;
  s.resize(n_boids, n_nodes);
  for (auto* v : {&s.x, &s.y, &s.vx, &s.vy, &s.nx, &s.ny, &s.ux, &s.uy})
    for (double& d : *v) d = random_finite(rng);
  return s;
}

void expect_bits_equal(const State& a, const State& b) {
  ASSERT_EQ(a.n_boids(), b.n_boids());
  ASSERT_EQ(a.n_nodes(), b.n_nodes());
  const std::vector<double> State::*fields[] = {&State::x,  &State::y,  &State::vx, &State::vy,
                                                &State::nx, &State::ny, &State::ux, &State::uy};
  for (const auto f : fields) {
    for (std::size_t i = 0; i < (a.*f).size(); ++i)
      ASSERT_EQ(std::bit_cast<std::uint64_t>((a.*f)[i]), std::bit_cast<std::uint64_t>((b.*f)[i]))
          << "element " << i << ": " << (a.*f)[i] << " vs " << (b.*f)[i];
  }
}

// A small valid file: 2 boids and 5 nodes.
const std::string kValid =
    "kind,x,y,vx,vy\n"
    "boid,0.1,0.2,1,0\n"
    "boid,-0.1,0.3,0,-1\n"
    "node,1,0,0,0\n"
    "node,0.3,0.95,0,0\n"
    "node,-0.8,0.58,0,0\n"
    "node,-0.8,-0.58,0,0\n"
    "node,0.3,-0.95,0,0\n";

TEST(StateCsv, RoundTripsRandomBitPatterns) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    State s = random_state(37, 23, seed);
    const State back = parse_state_csv(state_to_csv(s), "state.csv");
    expect_bits_equal(back, s);
  }
}

TEST(StateCsv, RoundTripsSpecialValues) {
  using L = std::numeric_limits<double>;
  const std::vector<double> values = {0.0,
                                      -0.0,
                                      L::denorm_min(),
                                      -L::denorm_min(),
                                      L::min(),
                                      std::nextafter(L::min(), 0.0),
                                      L::max(),
                                      L::lowest(),
                                      L::epsilon(),
                                      0.1,
                                      1.0 / 3.0,
                                      0.1 + 0.2,
                                      1e-310,
                                      -123456789012345678.0};
  State s;
  s.resize(static_cast<int>(values.size()), static_cast<int>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) {
    s.x[i] = s.ny[i] = values[i];
    s.y[i] = s.ux[i] = -values[i];
    s.vx[i] = s.uy[i] = values[values.size() - 1 - i];
    s.vy[i] = s.nx[i] = values[(i * 5) % values.size()];
  }
  expect_bits_equal(parse_state_csv(state_to_csv(s), "state.csv"), s);
}

TEST(StateCsv, Layout) {
  State s;
  s.resize(2, 5);
  s.x = {0.1, -0.0};
  s.vx = {1.5, 3.0};
  s.nx = {1, 2, 3, 4, 5};
  const std::string text = state_to_csv(s);
  EXPECT_EQ(text,
            "kind,x,y,vx,vy\n"
            "boid,0.10000000000000001,0,1.5,0\n"
            "boid,-0,0,3,0\n"
            "node,1,0,0,0\n"
            "node,2,0,0,0\n"
            "node,3,0,0,0\n"
            "node,4,0,0,0\n"
            "node,5,0,0,0\n");
}

TEST(StateCsv, NumbersAreThoseOfPrintf17g) {
  const State s = random_state(50, 50, 5);
  const std::string text = state_to_csv(s);
  std::string want = "kind,x,y,vx,vy\n";
  auto row = [&want](const char* kind, double a, double b, double c, double d) {
    want += kind;
    for (const double v : {a, b, c, d}) {
      std::array<char, 64> buf{};
      std::snprintf(buf.data(), buf.size(), ",%.17g", v);
      want += buf.data();
    }
    want += '\n';
  };
  for (int i = 0; i < s.n_boids(); ++i) row("boid", s.x[i], s.y[i], s.vx[i], s.vy[i]);
  for (int i = 0; i < s.n_nodes(); ++i) row("node", s.nx[i], s.ny[i], s.ux[i], s.uy[i]);
  EXPECT_EQ(text, want);
}

TEST(StateCsv, StepIsZero) {
  State s = random_state(3, 5, 9);
  s.step = 1234;
  EXPECT_EQ(parse_state_csv(state_to_csv(s), "state.csv").step, 0);
}

TEST(StateCsv, ParsesAHandWrittenFile) {
  const State s = parse_state_csv(kValid, "state.csv");
  EXPECT_EQ(s.n_boids(), 2);
  EXPECT_EQ(s.n_nodes(), 5);
  EXPECT_EQ(s.x[1], -0.1);
  EXPECT_EQ(s.vy[1], -1.0);
  EXPECT_EQ(s.nx[2], -0.8);
  EXPECT_EQ(s.ny[4], -0.95);
}

TEST(StateCsv, ToleratesLineEndings) {
  const State want = parse_state_csv(kValid, "state.csv");
  std::string crlf;
  for (const char c : kValid) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  EXPECT_EQ(parse_state_csv(crlf, "state.csv"), want);
  EXPECT_EQ(parse_state_csv(kValid.substr(0, kValid.size() - 1), "state.csv"), want);
  EXPECT_EQ(parse_state_csv(kValid + "\n", "state.csv"), want);
  EXPECT_EQ(parse_state_csv(crlf.substr(0, crlf.size() - 2), "state.csv"), want);
}

// kValid with line `line` (1-based) replaced by `text`.
std::string with_line(int line, const std::string& text) {
  std::string out;
  int n = 0;
  std::size_t pos = 0;
  while (pos < kValid.size()) {
    const auto nl = kValid.find('\n', pos);
    ++n;
    out += n == line ? text : kValid.substr(pos, nl - pos);
    out += '\n';
    pos = nl + 1;
  }
  return out;
}

TEST(StateCsv, HeaderErrors) {
  EXPECT_EQ(csv_error(""), "state.csv:1: missing the header 'kind,x,y,vx,vy'");
  EXPECT_EQ(csv_error(with_line(1, "kind,x,y,vx")),
            "state.csv:1: expected the header 'kind,x,y,vx,vy', found 'kind,x,y,vx'");
  EXPECT_EQ(csv_error(kValid.substr(kValid.find('\n') + 1)),
            "state.csv:1: expected the header 'kind,x,y,vx,vy', found 'boid,0.1,0.2,1,0'");
}

TEST(StateCsv, ColumnCount) {
  EXPECT_EQ(csv_error(with_line(3, "boid,1,2,3")),
            "state.csv:3: expected 5 columns (kind,x,y,vx,vy), found 4");
  EXPECT_EQ(csv_error(with_line(5, "node,1,2,3,4,5")),
            "state.csv:5: expected 5 columns (kind,x,y,vx,vy), found 6");
}

TEST(StateCsv, UnknownKind) {
  EXPECT_EQ(csv_error(with_line(2, "bird,0,0,0,0")),
            "state.csv:2: unknown kind 'bird' (expected boid or node)");
}

TEST(StateCsv, BoidAfterANode) {
  EXPECT_EQ(csv_error(kValid + "boid,0,0,0,0\n"),
            "state.csv:9: boid after the first node; the boids must come first");
}

TEST(StateCsv, BadNumbersNameTheColumn) {
  EXPECT_EQ(csv_error(with_line(3, "boid,0,0,0,abc")),
            "state.csv:3: column vy: 'abc' is not a number");
  EXPECT_EQ(csv_error(with_line(4, "node,1.5x,0,0,0")),
            "state.csv:4: column x: '1.5x' is not a number");
  EXPECT_EQ(csv_error(with_line(2, "boid,0,inf,0,0")),
            "state.csv:2: column y: 'inf' is not finite");
  EXPECT_EQ(csv_error(with_line(2, "boid,0,0,nan,0")),
            "state.csv:2: column vx: 'nan' is not finite");
  EXPECT_EQ(csv_error(with_line(2, "boid,1e999,0,0,0")),
            "state.csv:2: column x: '1e999' is out of range");
  EXPECT_EQ(csv_error(with_line(2, "boid,,0,0,0")), "state.csv:2: column x is empty");
}

// A 10 MB value is not echoed whole: a message quotes at most kQuoteLimit bytes of it, with its
// length.
TEST(StateCsv, LongValuesAreQuotedCutShort) {
  const std::string huge(10'000'000, '9');
  const std::string number = csv_error(with_line(3, "boid,0,0,0," + huge + "x"));
  EXPECT_EQ(number, "state.csv:3: column vy: '" + std::string(80, '9') +
                        "...' (10000001 bytes) is not a number");
  EXPECT_LT(csv_error(with_line(3, "boid,0," + huge + ",0,0")).size(), 200u);  // out of range
  EXPECT_EQ(csv_error(with_line(2, huge + ",0,0,0,0")),
            "state.csv:2: unknown kind '" + std::string(80, '9') +
                "...' (10000000 bytes) (expected boid or node)");
  EXPECT_EQ(csv_error(with_line(1, huge)),
            "state.csv:1: expected the header 'kind,x,y,vx,vy', found '" + std::string(80, '9') +
                "...' (10000000 bytes)");
}

TEST(StateCsv, EmptyLineInsideTheFile) {
  EXPECT_EQ(csv_error(with_line(4, "")), "state.csv:4: empty line");
}

TEST(StateCsv, TooFewParticles) {
  const std::string no_boids = "kind,x,y,vx,vy\n" + kValid.substr(kValid.find("node"));
  EXPECT_EQ(csv_error(no_boids), "state.csv: 0 boids; need at least 1");
  const std::string four_nodes = kValid.substr(0, kValid.rfind("node"));
  EXPECT_EQ(csv_error(four_nodes), "state.csv: 4 nodes; need at least 5");
  EXPECT_EQ(csv_error("kind,x,y,vx,vy\n"), "state.csv: 0 boids; need at least 1");
}

TEST(StateCsv, ToleratesSpacesAndPlusSigns) {
  const State s = parse_state_csv(with_line(2, "boid, +0.5 ,\t-2e-3,+1,0 "), "state.csv");
  EXPECT_EQ(s.x[0], 0.5);
  EXPECT_EQ(s.y[0], -2e-3);
  EXPECT_EQ(s.vx[0], 1.0);
}

class StateCsvFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("boidloop_state_csv_test_" + std::string(info->name()) +
                                        "_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_F(StateCsvFile, RoundTripsThroughAFile) {
  const State s = random_state(10, 8, 3);
  const fs::path path = dir_ / "state.csv";
  write_file_atomic(path, state_to_csv(s));
  expect_bits_equal(read_state_csv(path.string()), s);
}

TEST_F(StateCsvFile, ErrorsNameThePath) {
  const fs::path path = dir_ / "bad.csv";
  write_file_atomic(path, with_line(3, "boid,0,0,0,x"));
  try {
    read_state_csv(path.string());
    ADD_FAILURE() << "no error";
  } catch (const FormatError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ":3: column vy: 'x' is not a number");
  }
}

TEST_F(StateCsvFile, UnreadableFile) {
  const std::string path = (dir_ / "missing.csv").string();
  try {
    read_state_csv(path);
    ADD_FAILURE() << "no error";
  } catch (const FormatError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read '" + path + "': No such file or directory");
  }
  try {
    read_state_csv(dir_.string());
    ADD_FAILURE() << "no error";
  } catch (const FormatError& e) {
    EXPECT_TRUE(Contains(e.what(), "cannot read '" + dir_.string() + "'"));
    EXPECT_TRUE(Contains(e.what(), "directory"));
  }
}

}  // namespace
}  // namespace boidloop::io
