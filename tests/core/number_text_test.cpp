#include "core/number_text.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/params.hpp"

namespace boidloop {
namespace {

std::string to_chars_text(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

TEST(NumberText, SpellsLikeToChars) {
  EXPECT_EQ(shortest_text_portable(0.2), "0.2");
  EXPECT_EQ(shortest_text_portable(20000), "20000");
  EXPECT_EQ(shortest_text_portable(1e-5), "1e-05");
  EXPECT_EQ(shortest_text_portable(1e20), "1e+20");
  EXPECT_EQ(shortest_text_portable(-0.001), "-0.001");
  EXPECT_EQ(shortest_text_portable(0.0), "0");
  EXPECT_EQ(shortest_text_portable(std::numeric_limits<double>::infinity()), "inf");
}

// Every key's default and range ends, as messages and config files show them.
TEST(NumberText, ParamsValuesMatchToChars) {
  const Params p;
  for (const auto& spec : key_specs()) {
    const double v = get_number(p, spec.name);
    EXPECT_EQ(shortest_text_portable(v), to_chars_text(v)) << spec.name;
    EXPECT_EQ(shortest_text_portable(spec.min), to_chars_text(spec.min)) << spec.name;
    EXPECT_EQ(shortest_text_portable(spec.max), to_chars_text(spec.max)) << spec.name;
  }
}

// Doubles from random bit patterns cover every exponent, and powers of two the uneven rounding
// gaps; the portable text must be to_chars' text for each (a differing digit fails).
TEST(NumberText, RandomBitsMatchToChars) {
  std::vector<double> values;
  for (std::uint64_t i = 0; i < 20000; ++i) {
    std::uint64_t bits = (i * 0x9E3779B97F4A7C15ULL) ^ (i << 29) ^ 0x5DEECE66DULL;
    bits ^= bits >> 31;
    bits *= 0xBF58476D1CE4E5B9ULL;
    bits ^= bits >> 27;
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (v == v) values.push_back(v);
  }
  for (int k = -1074; k <= 1023; ++k) values.push_back(std::ldexp(1.0, k));
  for (int i = 1; i <= 1000; ++i) values.push_back(i * 0.001);
  int mismatches = 0;
  for (const double v : values) {
    if (shortest_text_portable(v) != to_chars_text(v) && ++mismatches <= 5)
      ADD_FAILURE() << to_chars_text(v) << " spelled " << shortest_text_portable(v);
  }
  EXPECT_EQ(mismatches, 0);
}

}  // namespace
}  // namespace boidloop

namespace boidloop {
namespace {

TEST(NumberText, ReadNumberReadsADecimalAtTheStartAsFromCharsDoes) {
  double v = 0;
  EXPECT_EQ(read_number("0.25*s", v), 4u);
  EXPECT_EQ(v, 0.25);
  EXPECT_EQ(read_number("-1e-3, 2", v), 5u);
  EXPECT_EQ(v, -1e-3);
  EXPECT_EQ(read_number("+1", v), 0u);  // no sign but '-'
  EXPECT_EQ(read_number(" 1", v), 0u);  // no leading space
  EXPECT_EQ(read_number("x", v), 0u);
  EXPECT_EQ(read_number("", v), 0u);
}

}  // namespace
}  // namespace boidloop
