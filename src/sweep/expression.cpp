#include "sweep/expression.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

namespace boidloop::sweep {

// Recursive descent over the grammar
//   sum     = product (("+" | "-") product)*
//   product = unary (("*" | "/") unary)*
//   unary   = "-" unary | "+" unary | power
//   power   = primary ("^" unary)?
//   primary = number | name | func "(" sum ")" | "(" sum ")"
class ExpressionParser {
 public:
  explicit ExpressionParser(std::string_view text) : text_(text) {}

  Expression run() {
    e_.root_ = sum();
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

  int sum() { return chain(&ExpressionParser::product, '+', Op::add, '-', Op::sub); }
  int product() { return chain(&ExpressionParser::unary, '*', Op::mul, '/', Op::div); }

  int unary() {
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
    skip_space();
    if (pos_ >= text_.size()) fail("expected a number, a name or '(' at the end");
    const char c = text_[pos_];
    if (eat('(')) {
      const int inner = sum();
      if (!eat(')')) fail("expected ')'");
      return inner;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name_or_call();
    fail("unexpected '" + std::string(1, c) + "'");
  }

  int number() {
    double v = 0;
    const char* begin = text_.data() + pos_;
    const auto [end, ec] = std::from_chars(begin, text_.data() + text_.size(), v);
    if (ec != std::errc() || !std::isfinite(v)) fail("not a number");
    pos_ += static_cast<std::size_t>(end - begin);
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
                                    : Op::name;
    if (func != Op::name) {
      if (!eat('(')) fail("expected '(' after " + word);
      const int arg = sum();
      if (!eat(')')) fail("expected ')' to close " + word + "(");
      return add(func, arg);
    }
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == '(')
      fail("unknown function '" + word + "'; the functions are sqrt, exp and log");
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
  Expression e_;
};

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
      return std::pow(eval(n.a, values), eval(n.b, values));
    case Op::neg:
      return -eval(n.a, values);
    case Op::sqrt:
      return std::sqrt(eval(n.a, values));
    case Op::exp:
      return std::exp(eval(n.a, values));
    case Op::log:
      return std::log(eval(n.a, values));
  }
  return std::nan("");
}

}  // namespace boidloop::sweep
