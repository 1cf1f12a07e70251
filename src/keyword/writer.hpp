// SPDX-License-Identifier: MIT
/// @file
/// @brief Writing a Deck back as normalised keyword text (fixed, long, i10 or free format).
#pragma once
#include <ostream>
#include <string>

#include "keyword/deck.hpp"

namespace pontoon::keyword {

/// Write `deck` as `*KEYWORD` (with `LONG=Y` / `I10=Y` for those formats), `*TITLE`, every
/// record that is not a directive, and `*END`. Parameters are written substituted, includes
/// expanded. The text reads back to the same values; in fixed and i10 format a real that has
/// no exact representation in its field width is written with the best precision that fits,
/// and a record whose integers or texts do not fit is written in long format (`+` suffix).
void write_deck(const Deck& deck, std::ostream& out, Format fmt = Format::Fixed);

/// Write one record (its keyword line and cards).
void write_record(const Deck& deck, const Record& rec, std::ostream& out, Format fmt);

/// Shortest text that reads back to exactly `v`, if it fits in `width` columns (0 = any
/// width); otherwise the most precise text that fits. Never longer than `width` when width >= 7.
std::string format_real(double v, int width);

/// Text of a value as it would be written (blank and defaulted values give ""), unlimited width.
std::string format_value(const Deck& deck, const Value& v);

}  // namespace pontoon::keyword
