// [derived] expressions: the arithmetic, its precedence, and the column of each syntax error.

#include "sweep/expression.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <string_view>

namespace boidloop::sweep {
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
  EXPECT_NE(error_of("cos(1)").find("unknown function 'cos'"), std::string::npos);
  EXPECT_NE(error_of("sqrt 4").find("expected '(' after sqrt"), std::string::npos);
  EXPECT_EQ(error_of(""), "at column 1: expected a number, a name or '(' at the end");
}

}  // namespace
}  // namespace boidloop::sweep
