#pragma once
// The small arithmetic of a sweep's [derived] keys, e.g. "0.1 * sqrt(n_boids / 400)", and of the
// loop's profiles, e.g. "1 - 0.9*(s < 0.25)": numbers, names, + - * / ^ (right-associative, above
// unary minus), comparisons < <= > >= (1 if true, else 0; below + and -), parentheses, and sqrt,
// exp, log, sin, cos, abs. exp, log, sin, cos and ^ use core/portable_math, so that a value is the
// same bits on every platform.

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace boidloop::io {

/// A malformed expression; what() says what and at which column (1-based).
class ExpressionError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class Expression {
 public:
  /// The longest text and the deepest nesting of parentheses, unary signs and powers parsed (so
  /// that neither parsing nor evaluation can exhaust the stack).
  static constexpr std::size_t kMaxLength = 4096;
  static constexpr int kMaxDepth = 64;

  /// Parses `text`; throws ExpressionError.
  static Expression parse(std::string_view text);

  /// The value with each name's value from `lookup`.
  double evaluate(const std::function<double(std::string_view)>& lookup) const;

  /// The names it uses, in order of first appearance.
  const std::vector<std::string>& names() const { return names_; }

 private:
  enum class Op {
    number,
    name,
    add,
    sub,
    mul,
    div,
    pow,
    neg,
    less,
    less_equal,
    greater,
    greater_equal,
    sqrt,
    exp,
    log,
    sin,
    cos,
    abs
  };
  struct Node {
    Op op;
    double value = 0;  // number
    int name = -1;     // index into names_
    int a = -1, b = -1;
  };
  friend class ExpressionParser;
  double eval(int node, const std::vector<double>& values) const;

  std::vector<Node> nodes_;
  std::vector<std::string> names_;
  int root_ = -1;
};

}  // namespace boidloop::io
