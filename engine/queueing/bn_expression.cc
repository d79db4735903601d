// A recursive-descent parser of the b_n expressions into a small tree, then evaluated per n.
#include "engine/queueing/bn_expression.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace flotilla::queueing {
namespace {

struct Node {
  char op = 0;  // '#' number, 'n', '+', '-', '*', '/', '^', '~' (negate), 'e' exp, '<' min, '>' max
  double value = 0.0;
  std::unique_ptr<Node> a, b;
  double eval(double n) const {
    switch (op) {
      case '#':
        return value;
      case 'n':
        return n;
      case '+':
        return a->eval(n) + b->eval(n);
      case '-':
        return a->eval(n) - b->eval(n);
      case '*':
        return a->eval(n) * b->eval(n);
      case '/':
        return a->eval(n) / b->eval(n);
      case '^':
        return std::pow(a->eval(n), b->eval(n));
      case '~':
        return -a->eval(n);
      case 'e':
        return std::exp(a->eval(n));
      case '<':
        return std::min(a->eval(n), b->eval(n));
      case '>':
        return std::max(a->eval(n), b->eval(n));
      default:
        return NAN;
    }
  }
};

struct ParseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Parser {
 public:
  explicit Parser(const std::string& t) : t_(t) {}
  std::unique_ptr<Node> parse() {
    auto e = sum();
    skip();
    if (i_ < t_.size()) fail("unexpected '" + std::string(1, t_[i_]) + "'");
    return e;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw ParseError("at column " + std::to_string(i_ + 1) + ": " + what);
  }
  void skip() {
    while (i_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[i_])) != 0) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < t_.size() && t_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  static std::unique_ptr<Node> make(char op, std::unique_ptr<Node> a, std::unique_ptr<Node> b) {
    auto n = std::make_unique<Node>();
    n->op = op;
    n->a = std::move(a);
    n->b = std::move(b);
    return n;
  }
  std::unique_ptr<Node> sum() {
    auto l = product();
    for (;;) {
      if (eat('+')) {
        l = make('+', std::move(l), product());
      } else if (eat('-')) {
        l = make('-', std::move(l), product());
      } else {
        return l;
      }
    }
  }
  std::unique_ptr<Node> product() {
    auto l = unary();
    for (;;) {
      if (eat('*')) {
        l = make('*', std::move(l), unary());
      } else if (eat('/')) {
        l = make('/', std::move(l), unary());
      } else {
        return l;
      }
    }
  }
  std::unique_ptr<Node> unary() {
    if (eat('-')) return make('~', unary(), nullptr);
    auto base = atom();
    if (eat('^')) return make('^', std::move(base), unary());  // right-associative
    return base;
  }
  std::unique_ptr<Node> atom() {
    skip();
    if (i_ >= t_.size()) fail("expected a number, n, a function or '('");
    if (eat('(')) {
      auto e = sum();
      if (!eat(')')) fail("expected ')'");
      return e;
    }
    const char c = t_[i_];
    if (std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '.') {
      const char* start = t_.c_str() + i_;
      char* end = nullptr;
      const double v = std::strtod(start, &end);
      i_ += static_cast<std::size_t>(end - start);
      auto n = std::make_unique<Node>();
      n->op = '#';
      n->value = v;
      return n;
    }
    std::string name;
    while (i_ < t_.size() && std::isalpha(static_cast<unsigned char>(t_[i_])) != 0) {
      name += t_[i_++];
    }
    if (name == "n") {
      auto n = std::make_unique<Node>();
      n->op = 'n';
      return n;
    }
    if (name == "exp" || name == "min" || name == "max") {
      if (!eat('(')) fail("expected '(' after " + name);
      auto a = sum();
      std::unique_ptr<Node> b;
      if (name != "exp") {
        if (!eat(',')) fail("expected ',' in " + name + "(x, y)");
        b = sum();
      }
      if (!eat(')')) fail("expected ')'");
      return make(name == "exp" ? 'e' : name == "min" ? '<' : '>', std::move(a), std::move(b));
    }
    if (name.empty()) fail("unexpected '" + std::string(1, c) + "'");
    fail("unknown name '" + name + "' (n, exp, min, max)");
  }

  const std::string& t_;
  std::size_t i_ = 0;
};

}  // namespace

std::optional<std::vector<double>> tabulate_bn_expression(const std::string& text, int count,
                                                          std::string* error) {
  std::unique_ptr<Node> tree;
  try {
    tree = Parser(text).parse();
  } catch (const ParseError& e) {
    *error = e.what();
    return std::nullopt;
  }
  std::vector<double> b;
  for (int n = 0; n < count; ++n) {
    const double v = tree->eval(static_cast<double>(n));
    if (!(v >= 0.0 && v <= 1.0)) {
      std::ostringstream s;
      s << "gives " << v << " at n = " << n << ", not a probability in [0, 1]";
      *error = s.str();
      return std::nullopt;
    }
    b.push_back(v);
  }
  return b;
}

}  // namespace flotilla::queueing
