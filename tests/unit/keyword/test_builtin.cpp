// SPDX-License-Identifier: MIT
/// @file
/// @brief The shipped keywords/ directory loads cleanly and reads a small real deck.
#include <gtest/gtest.h>

#include <sstream>

#include "keyword/writer.hpp"
#include "test_util.hpp"

using namespace pontoon;
using namespace pontoon::keyword;
using namespace pontoon::keyword::test;

namespace {

const SchemaRegistry& shipped(Diagnostics& d) {
  static Diagnostics diag;
  static SchemaRegistry reg = SchemaRegistry::load(PONTOON_KEYWORD_DIR, diag);
  d = diag;
  return reg;
}

}  // namespace

TEST(Builtin, SchemasLoadWithoutErrors) {
  Diagnostics d;
  const SchemaRegistry& reg = shipped(d);
  std::string msgs;
  for (const auto& x : d.items()) msgs += x.to_string() + "\n";
  EXPECT_FALSE(d.has_errors()) << msgs;
  EXPECT_GT(reg.all().size(), 10u);
}

TEST(Builtin, ReadsRealDeck) {
  Diagnostics sd;
  const SchemaRegistry& reg = shipped(sd);
  for (const char* k : {"*NODE", "*ELEMENT_SOLID", "*PART", "*MAT_NULL", "*DEFINE_CURVE"})
    if (!reg.find(k)) GTEST_SKIP() << k << " not in keywords/ yet";
  const std::string text =
      "*KEYWORD\n"
      "*TITLE\nbuiltin schema deck\n"
      "*PARAMETER\nR     dens    1000.0\n"
      "*NODE\n"
      "       1             0.0             0.0             0.0       0       0\n"
      "       2             1.0             0.0             0.0\n"
      "*ELEMENT_SOLID\n"
      "       1       1       1       2       2       2       2       2       2       2\n"
      "*PART\nwater\n         1         1         1         1\n"
      "*MAT_009_TITLE\nwater\n         1     &dens\n"
      "*DEFINE_CURVE_TITLE\ncurve\n         1\n                 0.0                 0.0\n"
      "                 1.0                 1.0\n"
      "*END\n";
  Diagnostics d;
  Deck deck = read_deck_text(text, "builtin.k", reg, d);
  std::string msgs;
  for (const auto& x : d.items()) msgs += x.to_string() + "\n";
  EXPECT_FALSE(d.has_errors()) << msgs;
  EXPECT_EQ(d.warning_count(), 0u) << msgs;
  EXPECT_EQ(deck.title, "builtin schema deck");
  const Record* mat = nullptr;
  for (const auto& r : deck.records)
    if (r.keyword() == "*MAT_NULL") mat = &r;
  ASSERT_TRUE(mat);
  EXPECT_TRUE(mat->has_option("TITLE"));
  EXPECT_DOUBLE_EQ(deck.card(*mat, 1).real("RO"), 1000.0);
  std::ostringstream out;
  write_deck(deck, out, Format::Long);
  Diagnostics d2;
  Deck back = read_deck_text(out.str(), "back.k", reg, d2);
  EXPECT_FALSE(d2.has_errors()) << out.str();
}
