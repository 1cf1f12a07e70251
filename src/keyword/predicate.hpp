// SPDX-License-Identifier: MIT
/// @file
/// @brief The small condition language of `when` attributes in keyword XML files.
///
/// Grammar (case-insensitive words):
///   expr    := and ( ("or" | "||") and )*
///   and     := not ( ("and" | "&&") not )*
///   not     := ("not" | "!") not | compare
///   compare := operand [ ("==" | "!=" | "<" | "<=" | ">" | ">=") operand
///                      | ["not"] "in" "(" operand ("," operand)* ")" ]
///   operand := number | 'text' | "text" | FIELD | "abs" "(" expr ")" | "OPTION" "(" NAME ")"
///            | "(" expr ")" | "-" operand
///            | "NEXT_LINE_STARTS_WITH" "(" 'text' ")" | "NEXT_LINE_LENGTH" "(" ")"
/// NEXT_LINE_STARTS_WITH tests the first columns of the data line the card would be read from
/// (false when no line is left); NEXT_LINE_LENGTH is its length without leading and trailing
/// blanks (0 when no line is left). They let a layout tell card variants apart by their text,
/// e.g. an MPP card 2 marked by '&' in column 1.
/// A number is true when non-zero, a text when non-empty. Text compares case-insensitively;
/// comparing a text with a number compares numerically when the text is a number.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pontoon::keyword {

/// A value seen by a predicate: a number or a text.
struct PredicateValue {
  bool is_text = false;
  double number = 0.0;
  std::string text;
};

/// What a predicate can ask about the block being read.
class PredicateContext {
 public:
  virtual ~PredicateContext() = default;
  /// Value of the named field (upper case); nullopt if unknown (then it counts as 0 / "").
  virtual std::optional<PredicateValue> field(std::string_view name) const = 0;
  /// Whether the option NAME (upper case) is active.
  virtual bool option(std::string_view name) const = 0;
  /// The data line the card would be read from; nullopt when the block has no line left.
  virtual std::optional<std::string_view> next_line() const { return std::nullopt; }
};

class Predicate {
 public:
  struct Node;
  ~Predicate();
  Predicate(Predicate&&) noexcept;
  Predicate& operator=(Predicate&&) noexcept;

  /// Compile `text`. On a syntax error returns null and sets `error`.
  static std::shared_ptr<const Predicate> parse(std::string_view text, std::string& error);

  bool evaluate(const PredicateContext& ctx) const;
  /// Field names referenced (upper case), for schema validation.
  const std::vector<std::string>& fields() const { return fields_; }
  /// Option names referenced through OPTION(NAME) (upper case).
  const std::vector<std::string>& options() const { return options_; }
  const std::string& text() const { return text_; }

 private:
  Predicate();
  std::unique_ptr<Node> root_;
  std::vector<std::string> fields_;
  std::vector<std::string> options_;
  std::string text_;
  friend class PredicateParser;
};

}  // namespace pontoon::keyword
