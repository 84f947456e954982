#include "io/expression.hpp"

#include <cctype>
#include <cmath>
#include <limits>

#include "core/number_text.hpp"
#include "core/portable_math.hpp"

namespace boidloop::io {

// Recursive descent over the grammar
//   compare = sum (("<" | "<=" | ">" | ">=") sum)?
//   sum     = product (("+" | "-") product)*
//   product = unary (("*" | "/") unary)*
//   unary   = "-" unary | "+" unary | power
//   power   = primary ("^" unary)?
//   primary = number | name | func "(" compare ")" | "(" compare ")"
// with the depth of nested unary, power and primary rules bounded (kMaxDepth), and each chain of
// one level bounded by the length: evaluation recurses no deeper than the tree.
class ExpressionParser {
 public:
  explicit ExpressionParser(std::string_view text) : text_(text) {}

  Expression run() {
    if (text_.size() > Expression::kMaxLength)
      throw ExpressionError("longer than " + std::to_string(Expression::kMaxLength) +
                            " characters");
    e_.root_ = compare();
    skip_space();
    if (pos_ < text_.size()) fail("unexpected '" + std::string(1, text_[pos_]) + "'");
    return std::move(e_);
  }

 private:
  using Op = Expression::Op;

  [[noreturn]] void fail(const std::string& what) const {
    throw ExpressionError("at column " + std::to_string(pos_ + 1) + ": " + what);
  }

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }

  bool eat(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  int add(Op op, int a = -1, int b = -1) {
    e_.nodes_.push_back({op, 0, -1, a, b});
    return static_cast<int>(e_.nodes_.size()) - 1;
  }

  // A left-associative chain of operands joined by the two operators of one precedence level:
  // a - b - c is (a - b) - c.
  int chain(int (ExpressionParser::*operand)(), char op_a, Op a, char op_b, Op b) {
    int left = (this->*operand)();
    for (;;) {
      if (eat(op_a))
        left = add(a, left, (this->*operand)());
      else if (eat(op_b))
        left = add(b, left, (this->*operand)());
      else
        return left;
    }
  }

  // A comparison of two sums, non-associative: "a < b < c" is refused.
  int compare() {
    const int left = sum();
    Op op;
    if (eat2('<', '='))
      op = Op::less_equal;
    else if (eat2('>', '='))
      op = Op::greater_equal;
    else if (eat('<'))
      op = Op::less;
    else if (eat('>'))
      op = Op::greater;
    else
      return left;
    const int node = add(op, left, sum());
    skip_space();
    if (pos_ < text_.size() && (text_[pos_] == '<' || text_[pos_] == '>'))
      fail("comparisons do not chain; use parentheses");
    return node;
  }

  bool eat2(char a, char b) {
    skip_space();
    if (pos_ + 1 < text_.size() && text_[pos_] == a && text_[pos_ + 1] == b) {
      pos_ += 2;
      return true;
    }
    return false;
  }

  // Counts the nesting of the recursive rules for as long as it lives.
  struct Deeper {
    ExpressionParser& p;
    explicit Deeper(ExpressionParser& parser) : p(parser) {
      if (++p.depth_ > Expression::kMaxDepth)
        p.fail("nested deeper than " + std::to_string(Expression::kMaxDepth) + " levels");
    }
    ~Deeper() { --p.depth_; }
    Deeper(const Deeper&) = delete;
    Deeper& operator=(const Deeper&) = delete;
  };

  int sum() { return chain(&ExpressionParser::product, '+', Op::add, '-', Op::sub); }
  int product() { return chain(&ExpressionParser::unary, '*', Op::mul, '/', Op::div); }

  int unary() {
    const Deeper guard(*this);
    if (eat('-')) return add(Op::neg, unary());
    if (eat('+')) return unary();
    return power();
  }

  int power() {
    const int base = primary();
    if (eat('^')) return add(Op::pow, base, unary());
    return base;
  }

  int primary() {
    const Deeper guard(*this);
    skip_space();
    if (pos_ >= text_.size()) fail("expected a number, a name or '(' at the end");
    const char c = text_[pos_];
    if (eat('(')) {
      const int inner = compare();
      if (!eat(')')) fail("expected ')'");
      return inner;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name_or_call();
    fail("unexpected '" + std::string(1, c) + "'");
  }

  int number() {
    double v = 0;
    const std::size_t read = read_number(text_.substr(pos_), v);
    if (read == 0 || !std::isfinite(v)) fail("not a number");
    pos_ += read;
    const int n = add(Op::number);
    e_.nodes_[n].value = v;
    return n;
  }

  int name_or_call() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() &&
           (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
      ++pos_;
    const std::string word(text_.substr(start, pos_ - start));
    const Op func = word == "sqrt"  ? Op::sqrt
                    : word == "exp" ? Op::exp
                    : word == "log" ? Op::log
                    : word == "sin" ? Op::sin
                    : word == "cos" ? Op::cos
                    : word == "abs" ? Op::abs
                                    : Op::name;
    if (func != Op::name) {
      if (!eat('(')) fail("expected '(' after " + word);
      const int arg = compare();
      if (!eat(')')) fail("expected ')' to close " + word + "(");
      return add(func, arg);
    }
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == '(')
      fail("unknown function '" + word + "'; the functions are sqrt, exp, log, sin, cos and abs");
    int index = -1;
    for (std::size_t i = 0; i < e_.names_.size(); ++i)
      if (e_.names_[i] == word) index = static_cast<int>(i);
    if (index < 0) {
      e_.names_.push_back(word);
      index = static_cast<int>(e_.names_.size()) - 1;
    }
    const int n = add(Op::name);
    e_.nodes_[n].name = index;
    return n;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  Expression e_;
};

namespace {

// a^b from the portable exp and log; an integer exponent by repeated squaring, exact where the
// products are (so 2^10 is 1024 and (-2)^3 is -8).
double raise(double a, double b) {
  if (b == std::floor(b) && std::fabs(b) <= 1024) {
    double result = 1, base = a;
    for (auto k = static_cast<long long>(std::fabs(b)); k > 0; k >>= 1) {
      if (k & 1) result *= base;
      base *= base;
    }
    return b < 0 ? 1 / result : result;
  }
  if (a < 0) return std::nan("");
  if (a == 0) return b > 0 ? 0.0 : std::numeric_limits<double>::infinity();
  return pmath::exp(b * pmath::log(a));
}

}  // namespace

Expression Expression::parse(std::string_view text) {
  return ExpressionParser(text).run();
}

double Expression::evaluate(const std::function<double(std::string_view)>& lookup) const {
  std::vector<double> values;
  values.reserve(names_.size());
  for (const auto& n : names_) values.push_back(lookup(n));
  return eval(root_, values);
}

double Expression::eval(int node, const std::vector<double>& values) const {
  const Node& n = nodes_[node];
  switch (n.op) {
    case Op::number:
      return n.value;
    case Op::name:
      return values[n.name];
    case Op::add:
      return eval(n.a, values) + eval(n.b, values);
    case Op::sub:
      return eval(n.a, values) - eval(n.b, values);
    case Op::mul:
      return eval(n.a, values) * eval(n.b, values);
    case Op::div:
      return eval(n.a, values) / eval(n.b, values);
    case Op::pow:
      return raise(eval(n.a, values), eval(n.b, values));
    case Op::neg:
      return -eval(n.a, values);
    case Op::sqrt:
      return std::sqrt(eval(n.a, values));
    case Op::less:
      return eval(n.a, values) < eval(n.b, values) ? 1.0 : 0.0;
    case Op::less_equal:
      return eval(n.a, values) <= eval(n.b, values) ? 1.0 : 0.0;
    case Op::greater:
      return eval(n.a, values) > eval(n.b, values) ? 1.0 : 0.0;
    case Op::greater_equal:
      return eval(n.a, values) >= eval(n.b, values) ? 1.0 : 0.0;
    case Op::exp:
      return pmath::exp(eval(n.a, values));
    case Op::log:
      return pmath::log(eval(n.a, values));
    case Op::sin:
    case Op::cos: {
      const double x = eval(n.a, values);
      if (!(std::fabs(x) <= 1e6)) return std::nan("");  // beyond the portable reduction
      double sn, cs;
      pmath::sincos(x, sn, cs);
      return n.op == Op::sin ? sn : cs;
    }
    case Op::abs:
      return std::fabs(eval(n.a, values));
  }
  return std::nan("");
}

}  // namespace boidloop::io
