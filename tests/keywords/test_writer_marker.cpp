// SPDX-License-Identifier: MIT
/// @file
/// @brief A card recognised by its text (`when="NEXT_LINE_STARTS_WITH('&')"`, the second _MPP
/// contact card) is written with its marker in the leading gap, so it reads back as that card
/// in fixed, long and free format (before the fix the marker was dropped and every later card
/// of the block shifted by one).
#include <gtest/gtest.h>

#include <sstream>

#include "keyword/deck.hpp"
#include "keyword/writer.hpp"
#include "kw_registry.hpp"

using namespace pontoon;
using namespace pontoon::keyword;

TEST(WriterMarker, MppSecondCardRoundTrips) {
  const SchemaRegistry& reg = kwtest::shipped();
  ASSERT_NE(reg.find("*CONTACT_AUTOMATIC_NODES_TO_SURFACE"), nullptr);
  const std::string text =
      "*KEYWORD\n*CONTACT_AUTOMATIC_NODES_TO_SURFACE_MPP\n"
      "         1       100\n"
      "&       12       0.5\n"
      "         7         8\n"
      "\n"
      "\n"
      "*END\n";
  auto find = [](const Deck& d) -> const Record* {
    for (const auto& r : d.records)
      if (r.keyword() == "*CONTACT_AUTOMATIC_NODES_TO_SURFACE") return &r;
    return nullptr;
  };
  Diagnostics d;
  Deck a = read_deck_text(text, "marker.k", reg, d);
  ASSERT_FALSE(d.has_errors());
  const Record* ra = find(a);
  ASSERT_NE(ra, nullptr);
  ASSERT_GE(ra->cards.size(), 5u);
  ASSERT_EQ(ra->cards[1].schema->name, "mpp2");
  for (Format fmt : {Format::Fixed, Format::Long, Format::Free}) {
    std::ostringstream out;
    write_deck(a, out, fmt);
    Diagnostics d2;
    Deck b = read_deck_text(out.str(), "written.k", reg, d2);
    EXPECT_EQ(d2.items().size(), 0u) << out.str();
    const Record* rb = find(b);
    ASSERT_NE(rb, nullptr);
    ASSERT_EQ(rb->cards.size(), ra->cards.size()) << out.str();
    EXPECT_EQ(rb->cards[1].schema->name, "mpp2") << out.str();
    EXPECT_EQ(b.card(*rb, 1).integer("CHKSEGS"), 12) << out.str();
    EXPECT_EQ(b.card(*rb, 1).real("PENSF"), 0.5) << out.str();
    EXPECT_EQ(b.card(*rb, 2).integer("SURFA"), 7) << out.str();
  }
}
