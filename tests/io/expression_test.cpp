// [derived] expressions: the arithmetic, its precedence, and the column of each syntax error.

#include "io/expression.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <cmath>
#include <string>
#include <string_view>

namespace boidloop::io {
namespace {

double eval(std::string_view text, double n_boids = 400) {
  return Expression::parse(text).evaluate([n_boids](std::string_view name) {
    return name == "n_boids" ? n_boids : 2.0;  // every other name is 2
  });
}

std::string error_of(std::string_view text) {
  try {
    Expression::parse(text);
  } catch (const ExpressionError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Expression, Fig2cRepulsionLength) {
  // d_repel = 0.1 sqrt(N/400): 0.1 at N = 400, 0.2 at N = 1600, 0.05 at N = 100.
  EXPECT_DOUBLE_EQ(eval("0.1 * sqrt(n_boids / 400)", 400), 0.1);
  EXPECT_DOUBLE_EQ(eval("0.1 * sqrt(n_boids / 400)", 1600), 0.2);
  EXPECT_DOUBLE_EQ(eval("0.1 * sqrt(n_boids / 400)", 100), 0.05);
}

TEST(Expression, PrecedenceAndAssociativity) {
  EXPECT_DOUBLE_EQ(eval("1 + 2 * 3"), 7);
  EXPECT_DOUBLE_EQ(eval("(1 + 2) * 3"), 9);
  EXPECT_DOUBLE_EQ(eval("8 / 4 / 2"), 1);    // left-associative
  EXPECT_DOUBLE_EQ(eval("10 - 4 - 3"), 3);   // left-associative
  EXPECT_DOUBLE_EQ(eval("2 ^ 3 ^ 2"), 512);  // right-associative
  EXPECT_DOUBLE_EQ(eval("-2 ^ 2"), -4);      // ^ binds tighter than unary minus
  EXPECT_DOUBLE_EQ(eval("2 ^ -1"), 0.5);
  EXPECT_DOUBLE_EQ(eval("+3 - -3"), 6);
}

TEST(Expression, FunctionsAndNumbers) {
  EXPECT_DOUBLE_EQ(eval("exp(log(5))"), 5);
  EXPECT_DOUBLE_EQ(eval("sqrt(16)"), 4);
  EXPECT_DOUBLE_EQ(eval("1e-3 * 2.5e2"), 0.25);
  EXPECT_DOUBLE_EQ(eval(".5"), 0.5);
}

TEST(Expression, NamesInOrderOfFirstUse) {
  const auto e = Expression::parse("b * a + b / c");
  ASSERT_EQ(e.names().size(), 3u);
  EXPECT_EQ(e.names()[0], "b");
  EXPECT_EQ(e.names()[1], "a");
  EXPECT_EQ(e.names()[2], "c");
  EXPECT_DOUBLE_EQ(e.evaluate([](std::string_view n) { return n == "a" ? 3.0 : 2.0; }), 7);
}

TEST(Expression, ErrorsSayWhatAndWhere) {
  EXPECT_EQ(error_of("1 +"), "at column 4: expected a number, a name or '(' at the end");
  EXPECT_EQ(error_of("(1 + 2"), "at column 7: expected ')'");
  EXPECT_EQ(error_of("2 * $"), "at column 5: unexpected '$'");
  EXPECT_EQ(error_of("1 2"), "at column 3: unexpected '2'");
  EXPECT_NE(error_of("tan(1)").find("unknown function 'tan'"), std::string::npos);
  EXPECT_NE(error_of("1 < 2 < 3").find("comparisons do not chain"), std::string::npos);
  EXPECT_NE(error_of("sqrt 4").find("expected '(' after sqrt"), std::string::npos);
  EXPECT_EQ(error_of(""), "at column 1: expected a number, a name or '(' at the end");
}

double value_of(std::string_view text, double s = 0) {
  return Expression::parse(text).evaluate(
      [s](std::string_view n) { return n == "s" ? s : std::numbers::pi; });
}

TEST(Expression, ComparisonsAreOneOrZeroAndBindLooserThanSums) {
  EXPECT_EQ(value_of("1 - 0.9*(s < 0.25)", 0.1), 1 - 0.9);
  EXPECT_EQ(value_of("1 - 0.9*(s < 0.25)", 0.25), 1);
  EXPECT_EQ(value_of("s <= 0.25", 0.25), 1);
  EXPECT_EQ(value_of("s > 0.5", 0.5), 0);
  EXPECT_EQ(value_of("s >= 0.5", 0.5), 1);
  EXPECT_EQ(value_of("1 + 1 < 3"), 1);  // (1 + 1) < 3
}

TEST(Expression, TrigAndPowersAreThePortableOnes) {
  // The portable sin and cos are within 2 ulp of the true values, so these are close, not equal.
  EXPECT_NEAR(value_of("cos(2*pi*s)", 0.25), 0.0, 1e-15);
  EXPECT_NEAR(value_of("sin(pi/6)"), 0.5, 1e-15);
  EXPECT_EQ(value_of("abs(-2.5)"), 2.5);
  EXPECT_EQ(value_of("2^10"), 1024);
  EXPECT_EQ(value_of("(-2)^3"), -8);
  EXPECT_EQ(value_of("2^-2"), 0.25);
  EXPECT_NEAR(value_of("2^0.5"), std::sqrt(2.0), 4e-16);
  EXPECT_TRUE(std::isnan(value_of("(-2)^0.5")));
}

TEST(Expression, NeitherATooLongNorATooDeepTextIsParsed) {
  // Bounded so that parsing and evaluation cannot run out of stack on hostile input.
  EXPECT_NE(error_of(std::string(Expression::kMaxLength + 1, '1')).find("longer than 4096"),
            std::string::npos);
  std::string deep(Expression::kMaxDepth + 1, '(');
  deep += '1';
  deep += std::string(Expression::kMaxDepth + 1, ')');
  EXPECT_NE(error_of(deep).find("nested deeper than 64 levels"), std::string::npos);
  EXPECT_NE(error_of(std::string(200, '-') + "1").find("nested deeper"), std::string::npos);
  std::string shallow(20, '(');
  shallow += '1';
  shallow += std::string(20, ')');
  EXPECT_EQ(value_of(shallow), 1);
  std::string chain = "1";
  for (int i = 0; i < 1000; ++i) chain += "+1";
  EXPECT_EQ(value_of(chain), 1001);
}

}  // namespace
}  // namespace boidloop::io
