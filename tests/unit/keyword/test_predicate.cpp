// SPDX-License-Identifier: MIT
/// @file
/// @brief `when` predicates and *PARAMETER_EXPRESSION arithmetic.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "keyword/expression.hpp"
#include "keyword/predicate.hpp"

using namespace pontoon::keyword;

namespace {

class MapContext : public PredicateContext {
 public:
  std::map<std::string, PredicateValue> fields;
  std::vector<std::string> opts;
  std::optional<std::string_view> line;
  std::optional<std::string_view> next_line() const override { return line; }
  std::optional<PredicateValue> field(std::string_view n) const override {
    auto it = fields.find(std::string(n));
    if (it == fields.end()) return std::nullopt;
    return it->second;
  }
  bool option(std::string_view n) const override {
    for (const auto& o : opts)
      if (o == n) return true;
    return false;
  }
  void num(const std::string& n, double v) { fields[n] = PredicateValue{false, v, {}}; }
  void text(const std::string& n, const std::string& v) { fields[n] = PredicateValue{true, 0.0, v}; }
};

bool eval(const std::string& text, const PredicateContext& ctx) {
  std::string err;
  auto p = Predicate::parse(text, err);
  EXPECT_TRUE(p) << text << ": " << err;
  return p && p->evaluate(ctx);
}

double expr(const std::string& text, std::map<std::string, double> params = {}) {
  std::string err;
  auto v = evaluate_expression(
      text,
      [&](std::string_view n, std::string&) -> std::optional<double> {
        auto it = params.find(std::string(n));
        if (it == params.end()) return std::nullopt;
        return it->second;
      },
      err);
  EXPECT_TRUE(v) << text << ": " << err;
  return v.value_or(NAN);
}

}  // namespace

TEST(Predicate, Comparisons) {
  MapContext c;
  c.num("ELFORM", 101);
  c.num("NIP", -12);
  c.text("SOLVER", "mech");
  c.opts = {"TITLE"};
  EXPECT_TRUE(eval("ELFORM == 101", c));
  EXPECT_FALSE(eval("ELFORM != 101", c));
  EXPECT_TRUE(eval("ELFORM >= 101 and ELFORM <= 105", c));
  EXPECT_TRUE(eval("ELFORM > 100 && ELFORM < 102", c));
  EXPECT_TRUE(eval("ELFORM in (101, 102, 103)", c));
  EXPECT_FALSE(eval("ELFORM not in (101, 102)", c));
  EXPECT_TRUE(eval("abs(NIP) > 10", c));
  EXPECT_TRUE(eval("NIP == -12", c));
  EXPECT_TRUE(eval("SOLVER == 'MECH'", c));
  EXPECT_TRUE(eval("SOLVER in (\"CESE\", \"MECH\")", c));
  EXPECT_TRUE(eval("OPTION(TITLE)", c));
  EXPECT_FALSE(eval("OPTION(ID)", c));
  EXPECT_TRUE(eval("not OPTION(ID) and (ELFORM == 1 or ELFORM == 101)", c));
  EXPECT_TRUE(eval("!(ELFORM == 1) || OPTION(ID)", c));
  EXPECT_FALSE(eval("UNSET", c));  // unknown field counts as 0
  EXPECT_TRUE(eval("UNSET == 0", c));
  EXPECT_TRUE(eval("option(title) and elform = 101", c));  // case-insensitive words, '=' read as '=='
}

TEST(Predicate, NextLine) {
  MapContext c;
  EXPECT_FALSE(eval("NEXT_LINE_STARTS_WITH('&')", c));
  EXPECT_TRUE(eval("NEXT_LINE_LENGTH() == 0", c));
  c.line = "&   1   2   ";
  EXPECT_TRUE(eval("NEXT_LINE_STARTS_WITH('&')", c));
  EXPECT_FALSE(eval("NEXT_LINE_STARTS_WITH('$')", c));
  EXPECT_TRUE(eval("NEXT_LINE_LENGTH() == 9", c));
  EXPECT_TRUE(eval("next_line_length() > 5 and not next_line_starts_with(\"x\")", c));
}

TEST(Predicate, FieldsAndOptionsListed) {
  std::string err;
  auto p = Predicate::parse("OPTION(ELLIPSE) and A == 1 or abs(B) > 2", err);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->fields(), (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(p->options(), (std::vector<std::string>{"ELLIPSE"}));
}

TEST(Predicate, SyntaxErrors) {
  for (const char* bad : {"A ==", "(A == 1", "A in 1, 2", "'abc", "A # 2", "foo(1)", "OPTION(1)", ""}) {
    std::string err;
    EXPECT_FALSE(Predicate::parse(bad, err)) << bad;
    EXPECT_FALSE(err.empty()) << bad;
  }
}

TEST(Expression, Arithmetic) {
  EXPECT_DOUBLE_EQ(expr("1 + 2 * 3"), 7.0);
  EXPECT_DOUBLE_EQ(expr("(1 + 2) * 3"), 9.0);
  EXPECT_DOUBLE_EQ(expr("2 ** 3 ** 2"), 512.0);
  EXPECT_DOUBLE_EQ(expr("2 ^ 10"), 1024.0);
  EXPECT_DOUBLE_EQ(expr("-2 ** 2"), -4.0);
  EXPECT_DOUBLE_EQ(expr("2 ** -1"), 0.5);
  EXPECT_DOUBLE_EQ(expr("10 / 4"), 2.5);
  EXPECT_DOUBLE_EQ(expr("--3"), 3.0);
  EXPECT_DOUBLE_EQ(expr("1.5e3 + 1.0d1"), 1510.0);
  EXPECT_DOUBLE_EQ(expr("pi"), M_PI);
  EXPECT_DOUBLE_EQ(expr("PI / 2"), M_PI / 2);
}

TEST(Expression, Functions) {
  EXPECT_NEAR(expr("sin(pi/2) + cos(0) + tan(0)"), 2.0, 1e-15);
  EXPECT_NEAR(expr("asin(1) + acos(1) + atan(1) * 4"), M_PI / 2 + M_PI, 1e-15);
  EXPECT_DOUBLE_EQ(expr("atan2(1, 1)"), M_PI / 4);
  EXPECT_DOUBLE_EQ(expr("sqrt(16) + exp(0) + log(1) + log10(100)"), 7.0);
  EXPECT_DOUBLE_EQ(expr("abs(-3) + min(4, 2, 8) + max(1, 5)"), 10.0);
  EXPECT_DOUBLE_EQ(expr("int(2.7) + nint(2.5) + int(-2.7)"), 2.0 + 3.0 - 2.0);
  EXPECT_DOUBLE_EQ(expr("sign(3, -1) + mod(7, 3) + pow(2, 5)"), -3.0 + 1.0 + 32.0);
  EXPECT_DOUBLE_EQ(expr("SQRT(4)"), 2.0);
}

TEST(Expression, Parameters) {
  std::map<std::string, double> p{{"rho", 7850.0}, {"g", 9.81}};
  EXPECT_DOUBLE_EQ(expr("&rho * g", p), 7850.0 * 9.81);
  EXPECT_DOUBLE_EQ(expr("-&g", p), -9.81);
  EXPECT_DOUBLE_EQ(expr("2*rho", p), 15700.0);
}

TEST(Expression, Errors) {
  for (const char* bad : {"1 +", "(1", "foo(1)", "undefined_x + 1", "1 / 0", "sqrt(-1)", "log(0)", "1 2", "&", "atan2(1)",
                          "mod(1, 0)", "max()"}) {
    std::string err;
    EXPECT_FALSE(evaluate_expression(bad, nullptr, err)) << bad;
    EXPECT_FALSE(err.empty()) << bad;
  }
}
