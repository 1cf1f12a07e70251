// SPDX-License-Identifier: MIT
/// @file
/// @brief The keywords the reader handles itself (*KEYWORD, *TITLE, *INCLUDE*, *PARAMETER*,
/// *COMMENT, *END), one hand-written test each, with the shipped layouts: their values are kept
/// on the directive record, their effect is seen on the other records, and a written deck
/// reads back to the same values.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "keyword/deck.hpp"
#include "keyword/writer.hpp"
#include "kw_registry.hpp"

using namespace pontoon;
using namespace pontoon::keyword;

namespace {

class Directives : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (std::filesystem::temp_directory_path() / "pontoon_kwall_XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string write(const std::string& rel, const std::string& text) {
    std::filesystem::path p = std::filesystem::path(dir_) / rel;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  Deck read(const std::string& text, Diagnostics& d) {
    return read_deck(write("main.k", text), kwtest::shipped(), d);
  }
  static std::string all(const Diagnostics& d) {
    std::string s;
    for (const auto& x : d.items()) s += x.to_string() + "\n";
    return s;
  }
  static std::vector<const Record*> find(const Deck& deck, const std::string& kw) {
    std::vector<const Record*> v;
    for (const auto& r : deck.records)
      if (r.keyword() == kw) v.push_back(&r);
    return v;
  }
  /// ENDTIM of every *CONTROL_TERMINATION, in order.
  static std::vector<double> endtims(const Deck& deck) {
    std::vector<double> v;
    for (const Record* r : find(deck, "*CONTROL_TERMINATION")) v.push_back(deck.card(*r, 0).real("ENDTIM"));
    return v;
  }
  /// Written in `fmt` and read again: the same ENDTIM values and title.
  void round_trip(const Deck& a, Format fmt) {
    std::ostringstream out;
    write_deck(a, out, fmt);
    Diagnostics d;
    Deck b = read_deck_text(out.str(), write("back/written.k", ""), kwtest::shipped(), d);
    EXPECT_FALSE(d.has_errors()) << all(d) << out.str();
    EXPECT_EQ(b.title, a.title);
    EXPECT_EQ(endtims(b), endtims(a)) << out.str();
  }
  std::string dir_;
};

const char* kTerm = "*CONTROL_TERMINATION\n";

}  // namespace

TEST_F(Directives, Keyword) {
  for (const char* k : {"*KEYWORD"}) ASSERT_NE(kwtest::shipped().find(k), nullptr) << k;
  Diagnostics d;
  // LONG=Y: the next block is read with 20-column fields.
  Deck deck = read(std::string("*KEYWORD 100m LONG=Y\n") + kTerm + "                 2.5                   7\n*END\n", d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  auto kw = find(deck, "*KEYWORD");
  ASSERT_EQ(kw.size(), 1u);
  EXPECT_TRUE(kw[0]->directive);
  ASSERT_EQ(endtims(deck), std::vector<double>{2.5});
  EXPECT_EQ(deck.card(*find(deck, "*CONTROL_TERMINATION")[0], 0).integer("ENDCYC"), 7);
  // *KEYWORD_ID: the ID card is kept on the directive record.
  Diagnostics d2;
  Deck deck2 = read(std::string("*KEYWORD_ID\nDECK-7\n") + kTerm + "       1.5\n*END\n", d2);
  EXPECT_FALSE(d2.has_errors()) << all(d2);
  auto kw2 = find(deck2, "*KEYWORD");
  ASSERT_EQ(kw2.size(), 1u);
  ASSERT_EQ(kw2[0]->cards.size(), 1u);
  EXPECT_EQ(deck2.card(*kw2[0], 0).text("ID"), "DECK-7");
  for (Format f : {Format::Fixed, Format::Long, Format::Free}) round_trip(deck, f);
}

TEST_F(Directives, Title) {
  Diagnostics d;
  Deck deck = read(std::string("*KEYWORD\n*TITLE\n  Wedge, 30 degrees  \n") + kTerm + "       1.0\n*END\n", d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  EXPECT_EQ(deck.title, "Wedge, 30 degrees");
  auto t = find(deck, "*TITLE");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_TRUE(t[0]->directive);
  ASSERT_EQ(t[0]->cards.size(), 1u);
  EXPECT_NE(deck.card(*t[0], 0).text("TITLE").find("Wedge, 30 degrees"), std::string::npos);
  for (Format f : {Format::Fixed, Format::Long, Format::Free}) round_trip(deck, f);
}

TEST_F(Directives, Include) {
  write("sub/part.k", std::string("*KEYWORD\n") + kTerm + "       3.0\n*END\n");
  write("sub/deeper/more.k", std::string(kTerm) + "       4.0\n");
  Diagnostics d;
  Deck deck = read(std::string("*KEYWORD\n*INCLUDE\nsub/part.k\nsub/deeper/more.k\n") + kTerm + "       5.0\n*END\n", d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  EXPECT_EQ(endtims(deck), (std::vector<double>{3.0, 4.0, 5.0}));
  auto inc = find(deck, "*INCLUDE");
  ASSERT_EQ(inc.size(), 1u);
  EXPECT_TRUE(inc[0]->directive);
  ASSERT_EQ(inc[0]->cards.size(), 2u);  // one row per file name
  EXPECT_EQ(deck.card(*inc[0], 1).text("FILENAME"), "sub/deeper/more.k");
  // A missing file is an error naming it; the required file name cannot be blank.
  Diagnostics d2;
  read("*KEYWORD\n*INCLUDE\nnot_there.k\n*END\n", d2);
  EXPECT_TRUE(d2.has_errors());
  EXPECT_NE(all(d2).find("not_there.k"), std::string::npos) << all(d2);
  for (Format f : {Format::Fixed, Format::Long, Format::Free}) round_trip(deck, f);  // includes expanded
}

TEST_F(Directives, IncludePath) {
  write("lib/a.k", std::string(kTerm) + "       6.0\n");
  Diagnostics d;
  Deck deck = read("*KEYWORD\n*INCLUDE_PATH\n" + dir_ + "/lib\n*INCLUDE\na.k\n*END\n", d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  EXPECT_EQ(endtims(deck), std::vector<double>{6.0});
  auto p = find(deck, "*INCLUDE_PATH");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(p[0]->directive);
  EXPECT_EQ(deck.card(*p[0], 0).text("FILENAME"), dir_ + "/lib");
}

TEST_F(Directives, IncludePathRelative) {
  write("lib2/b.k", std::string(kTerm) + "       7.0\n");
  Diagnostics d;
  Deck deck = read("*KEYWORD\n*INCLUDE_PATH_RELATIVE\nlib2\n*INCLUDE\nb.k\n*END\n", d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  EXPECT_EQ(endtims(deck), std::vector<double>{7.0});
  auto p = find(deck, "*INCLUDE_PATH_RELATIVE");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(deck.card(*p[0], 0).text("FILENAME"), "lib2");
}

TEST_F(Directives, IncludeTransformIsReadAndKept) {
  // The file is read (offsets and factors: test_model IncludeTransform.*) and the block is kept.
  write("t.k", std::string(kTerm) + "       8.0\n");
  Diagnostics d;
  Deck deck = read("*KEYWORD\n*INCLUDE_TRANSFORM\nt.k\n       100\n\n       2.0\n*END\n", d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  EXPECT_EQ(endtims(deck), std::vector<double>{8.0}) << all(d);  // FCTTIM 1: times unscaled
  auto p = find(deck, "*INCLUDE_TRANSFORM");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(p[0]->directive);
  ASSERT_GE(p[0]->cards.size(), 4u);
  EXPECT_EQ(deck.card(*p[0], 0).text("FILENAME"), "t.k");
  EXPECT_EQ(deck.card(*p[0], 1).integer("IDNOFF"), 100);
  EXPECT_EQ(deck.card(*p[0], 1).integer("IDEOFF"), 0);       // default
  EXPECT_EQ(deck.card(*p[0], 3).real("FCTMAS"), 2.0);
  EXPECT_EQ(deck.card(*p[0], 3).real("FCTTIM"), 1.0);         // default
}

TEST_F(Directives, Parameter) {
  Diagnostics d;
  Deck deck = read(std::string("*KEYWORD\n*PARAMETER\nR     tend     0.125I     ncyc        42\n") + kTerm +
                       "     &tend     &ncyc\n*END\n",
                   d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  EXPECT_EQ(endtims(deck), std::vector<double>{0.125});
  EXPECT_EQ(deck.card(*find(deck, "*CONTROL_TERMINATION")[0], 0).integer("ENDCYC"), 42);
  auto p = find(deck, "*PARAMETER");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(p[0]->directive);
  EXPECT_EQ(deck.card(*p[0], 0).text("PRMR2"), "I     ncyc");
  EXPECT_EQ(deck.card(*p[0], 0).text("VAL2"), "42");
  for (Format f : {Format::Fixed, Format::Long, Format::Free}) round_trip(deck, f);  // substituted
}

TEST_F(Directives, ParameterExpression) {
  Diagnostics d;
  Deck deck = read(std::string("*KEYWORD\n*PARAMETER\nR        a       2.0\n*PARAMETER_EXPRESSION\n"
                               "R     tend  &a * 0.5 + sqrt(4.0)\n") +
                       kTerm + "     &tend\n*END\n",
                   d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  EXPECT_EQ(endtims(deck), std::vector<double>{3.0});
  auto p = find(deck, "*PARAMETER_EXPRESSION");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(deck.card(*p[0], 0).text("EXPRESSION"), "&a * 0.5 + sqrt(4.0)");
}

TEST_F(Directives, ParameterDuplication) {
  Diagnostics d;
  Deck deck = read("*KEYWORD\n*PARAMETER_DUPLICATION\n         3\n*PARAMETER_DUPLICATION\n\n*END\n", d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  auto p = find(deck, "*PARAMETER_DUPLICATION");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(deck.card(*p[0], 0).integer("DFLAG"), 3);
  ASSERT_EQ(p[1]->cards.size(), 1u);
  EXPECT_EQ(deck.card(*p[1], 0).integer("DFLAG"), 1);  // default
}

TEST_F(Directives, Comment) {
  Diagnostics d;
  Deck deck = read(std::string("*KEYWORD\n*COMMENT\nanything, even 1.0 2.0 &undefined\n\n") + kTerm + "       9.0\n*END\n", d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  EXPECT_EQ(d.warning_count(), 0u) << all(d);
  EXPECT_EQ(endtims(deck), std::vector<double>{9.0});
  auto c = find(deck, "*COMMENT");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE(c[0]->directive);
  EXPECT_TRUE(c[0]->cards.empty());
  ASSERT_GE(c[0]->raw_lines.size(), 1u);
  EXPECT_EQ(c[0]->raw_lines[0], "anything, even 1.0 2.0 &undefined");
}

TEST_F(Directives, End) {
  Diagnostics d;
  Deck deck = read(std::string("*KEYWORD\n") + kTerm + "       1.0\n*END\n" + kTerm + "not a number\n", d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  EXPECT_EQ(endtims(deck), std::vector<double>{1.0});
  auto e = find(deck, "*END");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_TRUE(e[0]->directive);
  // The writer ends its output with *END, and nothing after it is lost on the way back.
  std::ostringstream out;
  write_deck(deck, out, Format::Fixed);
  EXPECT_EQ(out.str().substr(out.str().size() - 5), "*END\n");
}
