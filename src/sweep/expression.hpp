#pragma once
// The small arithmetic of a sweep's [derived] keys, e.g. "0.1 * sqrt(n_boids / 400)": numbers,
// names, + - * / ^ (right-associative, above unary minus), parentheses, sqrt, exp and log.

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace boidloop::sweep {

/// A malformed expression; what() says what and at which column (1-based).
class ExpressionError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class Expression {
 public:
  /// Parses `text`; throws ExpressionError.
  static Expression parse(std::string_view text);

  /// The value with each name's value from `lookup`.
  double evaluate(const std::function<double(std::string_view)>& lookup) const;

  /// The names it uses, in order of first appearance.
  const std::vector<std::string>& names() const { return names_; }

 private:
  enum class Op { number, name, add, sub, mul, div, pow, neg, sqrt, exp, log };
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

}  // namespace boidloop::sweep
