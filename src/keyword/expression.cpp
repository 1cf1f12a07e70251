// SPDX-License-Identifier: MIT
/// @file
/// @brief Recursive-descent evaluator of *PARAMETER_EXPRESSION expressions.
#include "keyword/expression.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <vector>

#include "keyword/lexer.hpp"

namespace pontoon::keyword {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_name_char(char c) { return is_name_start(c) || is_digit(c); }

class ExprParser {
 public:
  ExprParser(std::string_view s, const ParameterLookup& lookup) : s_(s), lookup_(lookup) {}

  std::optional<double> run(std::string& error) {
    double v = expr();
    skip();
    if (ok_ && pos_ < s_.size()) fail(fmt::format("unexpected '{}' at position {}", s_[pos_], pos_ + 1));
    if (ok_ && !std::isfinite(v)) fail("the result is not a finite number");
    if (!ok_) {
      error = err_;
      return std::nullopt;
    }
    return v;
  }

 private:
  void fail(std::string m) {
    if (ok_) err_ = std::move(m);
    ok_ = false;
  }
  void skip() {
    while (pos_ < s_.size() && is_blank_char(s_[pos_])) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  bool peek_pow() {
    skip();
    if (s_.substr(pos_, 2) == "**") {
      pos_ += 2;
      return true;
    }
    if (pos_ < s_.size() && s_[pos_] == '^') {
      ++pos_;
      return true;
    }
    return false;
  }

  double expr() {
    if (++depth_ > 200) {
      fail("expression nested too deeply");
      return 0.0;
    }
    double v = term();
    while (ok_) {
      if (eat('+')) v += term();
      else if (eat('-')) v -= term();
      else break;
    }
    --depth_;
    return v;
  }
  double term() {
    double v = unary();
    while (ok_) {
      skip();
      if (s_.substr(pos_, 2) == "**") break;
      if (eat('*')) v *= unary();
      else if (eat('/')) {
        double d = unary();
        if (ok_ && d == 0.0) fail("division by zero");
        else v /= d;
      } else {
        break;
      }
    }
    return v;
  }
  double unary() {
    if (++depth_ > 200) {
      fail("expression nested too deeply");
      return 0.0;
    }
    double v;
    if (eat('-')) v = -unary();
    else if (eat('+')) v = unary();
    else v = power();
    --depth_;
    return v;
  }
  double power() {
    double b = primary();
    if (ok_ && peek_pow()) {
      double e = unary();  // right associative; allows 2**-1
      return std::pow(b, e);
    }
    return b;
  }
  double primary() {
    skip();
    if (!ok_) return 0.0;
    if (pos_ >= s_.size()) {
      fail("unexpected end of expression");
      return 0.0;
    }
    char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      double v = expr();
      if (!eat(')')) fail("missing ')'");
      return v;
    }
    if (is_digit(c) || (c == '.' && pos_ + 1 < s_.size() && is_digit(s_[pos_ + 1]))) return number();
    bool amp = false;
    if (c == '&') {
      amp = true;
      ++pos_;
      if (pos_ >= s_.size() || !is_name_start(s_[pos_])) {
        fail("expected a parameter name after '&'");
        return 0.0;
      }
    }
    if (pos_ < s_.size() && is_name_start(s_[pos_])) {
      std::size_t b = pos_;
      while (pos_ < s_.size() && is_name_char(s_[pos_])) ++pos_;
      std::string_view name = s_.substr(b, pos_ - b);
      skip();
      if (!amp && pos_ < s_.size() && s_[pos_] == '(') {
        ++pos_;
        return call(to_upper(name));
      }
      std::string lerr;
      auto v = lookup_ ? lookup_(name, lerr) : std::nullopt;
      if (v) return *v;
      if (!lerr.empty()) {
        fail(lerr);
        return 0.0;
      }
      if (!amp && iequals(name, "PI")) return std::numbers::pi;
      fail(fmt::format("undefined parameter '{}'", name));
      return 0.0;
    }
    fail(fmt::format("unexpected '{}' at position {}", c, pos_ + 1));
    return 0.0;
  }
  double number() {
    std::size_t b = pos_;
    while (pos_ < s_.size() && (is_digit(s_[pos_]) || s_[pos_] == '.')) ++pos_;
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E' || s_[pos_] == 'd' || s_[pos_] == 'D')) {
      std::size_t save = pos_++;
      if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
      if (pos_ < s_.size() && is_digit(s_[pos_])) {
        while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
      } else {
        pos_ = save;
      }
    }
    double v = 0.0;
    std::string_view t = s_.substr(b, pos_ - b);
    if (parse_real(t, v) != NumStatus::Ok) fail(fmt::format("bad number '{}'", t));
    return v;
  }
  double call(const std::string& f) {
    std::vector<double> a;
    if (!eat(')')) {
      do {
        a.push_back(expr());
      } while (ok_ && eat(','));
      if (ok_ && !eat(')')) fail(fmt::format("missing ')' after the arguments of {}", f));
    }
    if (!ok_) return 0.0;
    auto need = [&](std::size_t n) {
      if (a.size() != n) {
        fail(fmt::format("{}() takes {} argument{}, got {}", f, n, n == 1 ? "" : "s", a.size()));
        return false;
      }
      return true;
    };
    using F1 = double (*)(double);
    static const struct {
      const char* name;
      F1 fn;
    } one[] = {{"SIN", [](double x) { return std::sin(x); }},    {"COS", [](double x) { return std::cos(x); }},
               {"TAN", [](double x) { return std::tan(x); }},    {"ASIN", [](double x) { return std::asin(x); }},
               {"ACOS", [](double x) { return std::acos(x); }},  {"ATAN", [](double x) { return std::atan(x); }},
               {"SINH", [](double x) { return std::sinh(x); }},  {"COSH", [](double x) { return std::cosh(x); }},
               {"TANH", [](double x) { return std::tanh(x); }},  {"SQRT", [](double x) { return std::sqrt(x); }},
               {"EXP", [](double x) { return std::exp(x); }},    {"LOG", [](double x) { return std::log(x); }},
               {"LN", [](double x) { return std::log(x); }},     {"LOG10", [](double x) { return std::log10(x); }},
               {"ABS", [](double x) { return std::fabs(x); }},   {"INT", [](double x) { return std::trunc(x); }},
               {"AINT", [](double x) { return std::trunc(x); }}, {"NINT", [](double x) { return std::round(x); }},
               {"ANINT", [](double x) { return std::round(x); }}, {"FLOOR", [](double x) { return std::floor(x); }},
               {"CEIL", [](double x) { return std::ceil(x); }}};
    for (const auto& o : one) {
      if (f == o.name) {
        if (!need(1)) return 0.0;
        double r = o.fn(a[0]);
        if (!std::isfinite(r)) fail(fmt::format("{}({}) is not defined", f, a[0]));
        return r;
      }
    }
    if (f == "ATAN2") return need(2) ? std::atan2(a[0], a[1]) : 0.0;
    if (f == "POW") return need(2) ? std::pow(a[0], a[1]) : 0.0;
    if (f == "SIGN") return need(2) ? (a[1] >= 0.0 ? std::fabs(a[0]) : -std::fabs(a[0])) : 0.0;
    if (f == "MOD") {
      if (!need(2)) return 0.0;
      if (a[1] == 0.0) {
        fail("mod() by zero");
        return 0.0;
      }
      return std::fmod(a[0], a[1]);
    }
    if (f == "MIN" || f == "MAX") {
      if (a.empty()) {
        fail(fmt::format("{}() needs at least one argument", f));
        return 0.0;
      }
      double r = a[0];
      for (double x : a) r = (f == "MIN") ? std::min(r, x) : std::max(r, x);
      return r;
    }
    fail(fmt::format("unknown function '{}'", f));
    return 0.0;
  }

  std::string_view s_;
  const ParameterLookup& lookup_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  bool ok_ = true;
  std::string err_;
};

}  // namespace

std::optional<double> evaluate_expression(std::string_view text, const ParameterLookup& lookup,
                                          std::string& error) {
  ExprParser p(text, lookup);
  return p.run(error);
}

}  // namespace pontoon::keyword
