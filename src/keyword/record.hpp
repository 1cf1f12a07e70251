// SPDX-License-Identifier: MIT
/// @file
/// @brief Parsed keyword blocks: typed field values that remember where they came from.
///
/// Memory matters (a 1M-node deck has ~16M values), so a Value is 16 bytes: strings live in the
/// Deck's string pool and the source line lives on the card, not on every value.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostics.hpp"
#include "keyword/schema.hpp"

namespace pontoon::keyword {

class Deck;

/// One field value. `Blank` means the field was empty and has no default.
struct Value {
  enum class Kind : std::uint8_t { Blank, Int, Real, String };
  union {
    std::int64_t i;
    double r;
    std::uint32_t s;  ///< index into Deck::strings()
  };
  Kind kind = Kind::Blank;
  bool defaulted = false;   ///< blank in the deck; the value is the schema default
  bool from_parameter = false;
  Value() : i(0) {}
};
static_assert(sizeof(Value) == 16);

/// Which text format a block (or card) was written in.
enum class Format : std::uint8_t { Fixed, Long, I10, Free };

/// One card of a record (or one row of a table).
struct Card {
  const CardSchema* schema = nullptr;
  std::uint32_t first = 0;   ///< index of the first value in Record::values
  std::uint32_t line = 0;    ///< 1-based line in Record's file
  Format format = Format::Fixed;
};

/// One keyword block. Cards follow the schema order: option pre-cards, then the data cards as
/// present in the deck (repeated groups expanded, absent optional cards omitted).
struct Record {
  const KeywordSchema* schema = nullptr;  ///< null for an unknown keyword (kept raw)
  std::string written_as;                 ///< keyword line as written, e.g. "*MAT_009_TITLE"
  std::vector<std::string> options;       ///< options active ("TITLE", "ID", ...)
  std::uint32_t file = 0;                 ///< index into Deck::files()
  std::uint32_t line = 0;                 ///< line of the keyword line
  Format format = Format::Fixed;
  std::vector<Card> cards;
  std::vector<Value> values;
  std::vector<std::string> raw_lines;     ///< data lines, kept only for unknown keywords and directives
  /// A block the reader handles itself (*KEYWORD, *TITLE, *INCLUDE*, *PARAMETER*, *COMMENT,
  /// *END). Kept for `dump`; its values are parsed with its schema when one exists (without
  /// diagnostics), its raw_lines are always kept, and the writer does not write it back.
  bool directive = false;

  const std::string& keyword() const;     ///< canonical name (schema name, or written_as if unknown)
  bool has_option(std::string_view opt) const;
  /// Number of values of card `k` (one per schema field, <unused> gaps included as blanks).
  std::size_t value_count(std::size_t k) const { return cards[k].schema ? cards[k].schema->fields.size() : 0; }
};

/// Typed access to one card of a record: `CardView c = deck.card(rec, k); c.real("RO")`.
class CardView {
 public:
  CardView(const Deck& deck, const Record& rec, std::size_t card);
  const CardSchema& schema() const { return *card_->schema; }
  const Card& card() const { return *card_; }
  SourceLoc loc() const;
  /// Field index by name, -1 if the card has no such field.
  int index(std::string_view field) const;
  const Value& value(std::string_view field) const;  ///< throws pontoon::Error on unknown name
  bool is_blank(std::string_view field) const;       ///< no value and no default
  bool was_blank(std::string_view field) const;      ///< blank in the deck (default or not)
  std::int64_t integer(std::string_view field, std::int64_t fallback = 0) const;
  double real(std::string_view field, double fallback = 0.0) const;
  std::string text(std::string_view field, std::string fallback = {}) const;

 private:
  const Deck* deck_;
  const Record* rec_;
  const Card* card_;
};

}  // namespace pontoon::keyword
