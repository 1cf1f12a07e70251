// SPDX-License-Identifier: MIT
/// @file
/// @brief Fortran number parsing and line splitting.
#include <gtest/gtest.h>

#include "keyword/lexer.hpp"

using namespace pontoon::keyword;

namespace {

double real_of(std::string_view s) {
  double d = -999.0;
  EXPECT_EQ(parse_real(s, d), NumStatus::Ok) << s;
  return d;
}

}  // namespace

TEST(Lexer, FortranReals) {
  EXPECT_DOUBLE_EQ(real_of("1"), 1.0);
  EXPECT_DOUBLE_EQ(real_of("1."), 1.0);
  EXPECT_DOUBLE_EQ(real_of(".5"), 0.5);
  EXPECT_DOUBLE_EQ(real_of("-.5"), -0.5);
  EXPECT_DOUBLE_EQ(real_of("+2.5"), 2.5);
  EXPECT_DOUBLE_EQ(real_of("1.e5"), 1e5);
  EXPECT_DOUBLE_EQ(real_of("1e5"), 1e5);
  EXPECT_DOUBLE_EQ(real_of("1.0E+05"), 1e5);
  EXPECT_DOUBLE_EQ(real_of("1.0D5"), 1e5);
  EXPECT_DOUBLE_EQ(real_of("1.0d-5"), 1e-5);
  EXPECT_DOUBLE_EQ(real_of("1.0+5"), 1e5);
  EXPECT_DOUBLE_EQ(real_of("3.5-10"), 3.5e-10);
  EXPECT_DOUBLE_EQ(real_of("-2.1+5"), -2.1e5);
  EXPECT_DOUBLE_EQ(real_of("7850"), 7850.0);
}

TEST(Lexer, BadReals) {
  double d = 0;
  EXPECT_EQ(parse_real("", d), NumStatus::Blank);
  EXPECT_EQ(parse_real("abc", d), NumStatus::Text);
  EXPECT_EQ(parse_real("nan", d), NumStatus::Text);
  EXPECT_EQ(parse_real("inf", d), NumStatus::Text);
  EXPECT_EQ(parse_real("E5", d), NumStatus::Text);
  EXPECT_EQ(parse_real("1.2.3", d), NumStatus::Malformed);
  EXPECT_EQ(parse_real("1e", d), NumStatus::Malformed);
  EXPECT_EQ(parse_real("--1", d), NumStatus::Malformed);
  EXPECT_EQ(parse_real("1 2", d), NumStatus::Malformed);
  EXPECT_EQ(parse_real(".", d), NumStatus::Malformed);
  EXPECT_EQ(parse_real("1e999", d), NumStatus::Range);
}

TEST(Lexer, Integers) {
  std::int64_t i = 0;
  EXPECT_EQ(parse_int("5", i), NumStatus::Ok);
  EXPECT_EQ(i, 5);
  EXPECT_EQ(parse_int("-12", i), NumStatus::Ok);
  EXPECT_EQ(i, -12);
  EXPECT_EQ(parse_int("+7", i), NumStatus::Ok);
  EXPECT_EQ(i, 7);
  EXPECT_EQ(parse_int("5.0", i), NumStatus::Ok);
  EXPECT_EQ(i, 5);
  EXPECT_EQ(parse_int("1e3", i), NumStatus::Ok);
  EXPECT_EQ(i, 1000);
  EXPECT_EQ(parse_int("5.5", i), NumStatus::Fraction);
  EXPECT_EQ(parse_int("x1", i), NumStatus::Text);
  EXPECT_EQ(parse_int("1x", i), NumStatus::Malformed);
  EXPECT_EQ(parse_int("99999999999999999999", i), NumStatus::Range);
  EXPECT_EQ(parse_int("9999999999", i), NumStatus::Ok);
  EXPECT_EQ(i, 9999999999LL);
}

TEST(Lexer, Lines) {
  LineCursor c("a\r\nb\n\nc");
  std::string_view l;
  std::uint32_t n = 0;
  ASSERT_TRUE(c.next(l, n));
  EXPECT_EQ(l, "a");
  EXPECT_EQ(n, 1u);
  ASSERT_TRUE(c.next(l, n));
  EXPECT_EQ(l, "b");
  ASSERT_TRUE(c.next(l, n));
  EXPECT_EQ(l, "");
  ASSERT_TRUE(c.next(l, n));
  EXPECT_EQ(l, "c");
  EXPECT_EQ(n, 4u);
  EXPECT_FALSE(c.next(l, n));
  EXPECT_EQ(trim("  x y \t"), "x y");
  EXPECT_TRUE(iequals("Abc", "aBC"));
}
