// SPDX-License-Identifier: MIT
/// @file
/// @brief Writing decks back: real formatting and fixed / long / i10 / free round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "keyword/lexer.hpp"
#include "keyword/writer.hpp"
#include "test_util.hpp"

using namespace pontoon;
using namespace pontoon::keyword;
using namespace pontoon::keyword::test;

TEST(FormatReal, ShortestThatFits) {
  EXPECT_EQ(format_real(1.0, 10), "1.");
  EXPECT_EQ(format_real(0.5, 10), "0.5");
  EXPECT_EQ(format_real(-2.5e-10, 10), "-2.5e-10");
  EXPECT_EQ(format_real(1e20, 10), "1e20");
  EXPECT_EQ(format_real(7850.0, 10), "7850.");
  EXPECT_EQ(format_real(0.0, 10), "0.");
  EXPECT_EQ(format_real(0.1, 0), "0.1");
  EXPECT_EQ(format_real(1.0 / 3.0, 0), "0.3333333333333333");
  for (double v : {1.0 / 3.0, -1.0 / 3.0, M_PI * 1e-17, -M_PI * 1e200, 123456789.123, 1e-300, 0.1 + 0.2}) {
    for (int w : {8, 10, 16, 20}) {
      std::string s = format_real(v, w);
      EXPECT_LE(static_cast<int>(s.size()), w) << v << " " << s;
      double back = 0;
      ASSERT_EQ(parse_real(s, back), NumStatus::Ok) << s;
      EXPECT_NEAR(back, v, std::fabs(v) * (w >= 20 ? 1e-13 : (w >= 10 ? 1e-3 : 2e-2))) << s;
    }
    // Unlimited width: the exact shortest representation.
    double back = 0;
    parse_real(format_real(v, 0), back);
    EXPECT_EQ(back, v);
  }
}

namespace {

class WriterTest : public SchemaFixture {
 protected:
  /// Field-by-field equality of two decks' non-directive records.
  void expect_same(const Deck& a, const Deck& b, bool exact_reals) {
    std::vector<const Record*> ra, rb;
    for (const auto& r : a.records)
      if (!r.directive) ra.push_back(&r);
    for (const auto& r : b.records)
      if (!r.directive) rb.push_back(&r);
    ASSERT_EQ(ra.size(), rb.size());
    EXPECT_EQ(a.title, b.title);
    for (std::size_t k = 0; k < ra.size(); ++k) {
      const Record& x = *ra[k];
      const Record& y = *rb[k];
      ASSERT_EQ(x.keyword(), y.keyword());
      EXPECT_EQ(x.options, y.options) << x.keyword();
      if (!x.schema) {
        EXPECT_EQ(x.raw_lines, y.raw_lines);
        continue;
      }
      ASSERT_EQ(x.cards.size(), y.cards.size()) << x.keyword();
      for (std::size_t c = 0; c < x.cards.size(); ++c) {
        ASSERT_EQ(x.cards[c].schema, y.cards[c].schema);
        for (std::size_t f = 0; f < x.value_count(c); ++f) {
          const Value& u = x.values[x.cards[c].first + f];
          const Value& v = y.values[y.cards[c].first + f];
          std::string where = x.keyword() + " card " + std::to_string(c) + " field " + x.cards[c].schema->fields[f].name;
          ASSERT_EQ(u.kind, v.kind) << where;
          EXPECT_EQ(u.defaulted, v.defaulted) << where;
          if (u.kind == Value::Kind::Int) {
            EXPECT_EQ(u.i, v.i) << where;
          }
          if (u.kind == Value::Kind::String) {
            EXPECT_EQ(a.string(u.s), b.string(v.s)) << where;
          }
          if (u.kind == Value::Kind::Real) {
            if (exact_reals) {
              EXPECT_EQ(u.r, v.r) << where;
            } else {
              EXPECT_NEAR(u.r, v.r, std::fabs(u.r) * 1e-3) << where;
            }
          }
        }
      }
    }
  }

  std::string deck_text() {
    return "*KEYWORD\n"
           "*TITLE\n"
           "round trip model\n"
           "*PARAMETER\n"
           "R     dens    7850.0\n"
           "*NODE\n"
           "       1             0.0       0.1234567  -1.23456789e-7       7       0\n"
           "       2  1.0000000001+3\n"
           "       3\n"
           "123456789,1.5,2.5,3.5\n"  // needs more than 8 columns: long format in fixed output
           "*ELEMENT_SOLID\n"
           "       1       1       1       2       3       4       5       6       7       8\n"
           "*PART\n"
           "steel, hot rolled\n"
           "         1         1         1\n"
           "*MAT_009_TITLE\n"
           "water\n"
           "         1     &dens       0.0\n"
           "*SECTION_SHELL_TITLE\n"
           "shell\n"
           "         1       101       0.8333333\n"
           "       0.1       0.1\n"
           "        12\n"
           "                 ABC\n"
           "*SET_NODE_LIST_TITLE\n"
           "node set\n"
           "         5                                         ICFD\n"
           "         1         2         3         4         5         6         7         8\n"
           "         9\n"
           "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID_MPP\n"
           "        42sph, plate\n"
           "\n"
           "         7         8\n"
           "\n"
           "\n"
           "*DEFINE_CURVE\n"
           "         5\n"
           "                 0.0                 0.0\n"
           "  0.3333333333333333               1e+20\n"
           "*SECTION_SOLID\n"
           "         1         2         0                              0.5       0.25\n"
           "*UNKNOWN_THING\n"
           " raw line 1\n"
           "*END\n";
  }

  void round_trip(Format fmt, bool exact) {
    Diagnostics d1;
    Deck a = read(deck_text(), d1);
    EXPECT_FALSE(d1.has_errors()) << all(d1);
    std::ostringstream out;
    write_deck(a, out, fmt);
    Diagnostics d2;
    Deck b = read(out.str(), d2, "written.k");
    EXPECT_FALSE(d2.has_errors()) << all(d2) << out.str();
    expect_same(a, b, exact);
    // Writing the re-read deck gives the same text (normal form is stable).
    std::ostringstream out2;
    write_deck(b, out2, fmt);
    EXPECT_EQ(out.str(), out2.str());
  }
};

}  // namespace

TEST_F(WriterTest, RoundTripFixed) { round_trip(Format::Fixed, false); }
TEST_F(WriterTest, RoundTripLongIsExact) { round_trip(Format::Long, true); }
TEST_F(WriterTest, RoundTripFreeIsExact) { round_trip(Format::Free, true); }
TEST_F(WriterTest, RoundTripI10) { round_trip(Format::I10, false); }

TEST_F(WriterTest, OutputShape) {
  Diagnostics d;
  Deck a = read(deck_text(), d);
  std::ostringstream fixed, lng, fr;
  write_deck(a, fixed, Format::Fixed);
  write_deck(a, lng, Format::Long);
  write_deck(a, fr, Format::Free);
  const std::string f = fixed.str(), l = lng.str(), r = fr.str();
  EXPECT_EQ(f.rfind("*KEYWORD\n*TITLE\nround trip model\n", 0), 0u) << f;
  EXPECT_EQ(l.rfind("*KEYWORD LONG=Y\n", 0), 0u);
  EXPECT_NE(f.find("*MAT_NULL_TITLE\nwater\n         1     7850."), std::string::npos) << f;
  EXPECT_NE(f.find("*NODE+\n"), std::string::npos) << f;  // the 9-digit node ID does not fit I8
  EXPECT_NE(f.find("*UNKNOWN_THING\n raw line 1\n"), std::string::npos);
  EXPECT_NE(l.find("*UNKNOWN_THING-\n raw line 1\n"), std::string::npos) << l;
  EXPECT_EQ(f.find("*PARAMETER"), std::string::npos);
  EXPECT_NE(f.find("*END\n"), std::string::npos);
  EXPECT_NE(r.find("\n1,1,1,2,3,4,5,6,7,8\n"), std::string::npos) << r;
  EXPECT_NE(r.find("\nsteel, hot rolled\n1,1,1\n"), std::string::npos) << r;
  for (std::size_t p = 0, e; p < f.size(); p = e + 1) {
    e = f.find('\n', p);
    std::string_view line(f.data() + p, e - p);
    EXPECT_TRUE(line.empty() || line.back() != ' ') << "trailing blank: '" << line << "'";
  }
}
