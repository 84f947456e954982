#include "core/params_toml.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

namespace boidloop {
namespace {

::testing::AssertionResult Contains(const std::string& text, std::string_view part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

TEST(TomlReal, IsTheShortestTextWithAFractionOrAnExponent) {
  EXPECT_EQ(toml_real(0.2), "0.2");
  EXPECT_EQ(toml_real(20.0), "20.0");
  EXPECT_EQ(toml_real(0.0), "0.0");
  EXPECT_EQ(toml_real(-3.0), "-3.0");
  EXPECT_EQ(toml_real(1e-05), "1e-05");
  EXPECT_EQ(toml_real(1e300), "1e+300");
  EXPECT_EQ(toml_real(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(toml_real(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(TomlReal, ReadsBackAsTheSameDouble) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20000; ++trial) {
    const double v = std::bit_cast<double>(rng());
    if (!std::isfinite(v)) continue;
    const std::string text = toml_real(v);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(std::strtod(text.c_str(), nullptr)),
              std::bit_cast<std::uint64_t>(v))
        << text;
    EXPECT_NE(text.find_first_of(".e"), std::string::npos) << text;
  }
}

TEST(TomlString, QuotesAndEscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(toml_string("gas"), "\"gas\"");
  EXPECT_EQ(toml_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(toml_string("tab\there\x7f"), "\"tab\\u0009here\\u007f\"");
  EXPECT_EQ(toml_string("1 - 0.9*(s < 0.25)"), "\"1 - 0.9*(s < 0.25)\"");  // no escape needed
}

TEST(ParamsToml, PutsEveryKeyInItsTableWithItsSymbolAndMeaning) {
  const std::string text = params_toml(Params{});
  const auto model = text.find("[model]\n");
  const auto run = text.find("[run]\n");
  const auto analysis = text.find("[analysis]\n");
  ASSERT_NE(model, std::string::npos);
  ASSERT_NE(run, std::string::npos);
  ASSERT_NE(analysis, std::string::npos);
  EXPECT_LT(model, run);
  EXPECT_LT(run, analysis);
  for (const KeySpec& s : key_specs()) {
    std::string needle(1, '\n');
    needle.append(s.name).append(" = ");
    const auto at = text.find(needle);
    ASSERT_NE(at, std::string::npos) << s.name;
    const std::string_view table = at > analysis ? "analysis" : at > run ? "run" : "model";
    EXPECT_EQ(table, s.table) << s.name;
    const std::string line = text.substr(at + 1, text.find('\n', at + 1) - at - 1);
    EXPECT_TRUE(Contains(line, "  # ")) << s.name;
    EXPECT_TRUE(Contains(line, s.meaning)) << s.name;
    if (!s.symbol.empty()) {
      EXPECT_TRUE(Contains(line, s.symbol)) << s.name;
    }
  }
  EXPECT_TRUE(Contains(text, "\nn_boids = 400 "));
  EXPECT_TRUE(Contains(text, "\nseed = 1 "));
  EXPECT_TRUE(Contains(text, "\nd_align = 0.2 "));
  EXPECT_TRUE(Contains(text, "\nk_spring = 20000.0 "));
  EXPECT_TRUE(Contains(text, "\nstart = \"rotating\" "));
  EXPECT_TRUE(Contains(text, "\nintegrator = \"semi_implicit\" "));
  EXPECT_TRUE(Contains(text, "# d_align [R]: alignment distance, Eq. (7)\n"));
}

TEST(ParamsToml, WritesTheValuesOfItsParams) {
  Params p;
  p.n_boids = 77;
  p.d_align = 0.1 + 0.2;
  p.integrator = Integrator::explicit_euler;
  const std::string text = params_toml(p);
  EXPECT_TRUE(Contains(text, "\nn_boids = 77 "));
  EXPECT_TRUE(Contains(text, "\nd_align = 0.30000000000000004 "));
  EXPECT_TRUE(Contains(text, "\nintegrator = \"explicit_euler\" "));
}

}  // namespace
}  // namespace boidloop
