// SPDX-License-Identifier: MIT
/// @file
/// @brief Keyword layouts loaded from keywords/**/*.xml (see keywords/README.md for the format).
///
/// The schema is pure data: the reader walks it and never contains keyword-specific code.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"

namespace pontoon::keyword {

enum class FieldType : std::uint8_t { Int, Real, String };
enum class Support : std::uint8_t { Simulated, Parsed, Ignored };

const char* to_string(FieldType t);
const char* to_string(Support s);

/// One field of a card. `width` is the standard (short) fixed-format width.
struct FieldSchema {
  std::string name;          ///< LS-DYNA name, upper case ("" for an <unused> gap)
  FieldType type = FieldType::Real;
  int width = 10;
  bool unused = false;       ///< column gap: skipped when reading, blank when writing
  bool required = false;     ///< blank is an error
  std::optional<double> default_number;   ///< default for Int/Real fields (blank otherwise)
  std::optional<std::string> default_text;///< default for String fields
  std::vector<double> allowed;            ///< allowed numeric values (empty = any)
  std::vector<std::string> allowed_text;  ///< allowed string values (upper case; empty = any)
  /// support="ignored": the engine does not act on the field; a value other than the default
  /// is reported as an ignored input (keywords/README.md, "Support of fields and options").
  bool ignored = false;
  /// simulated="v1 v2 ...": the only values the engine acts on (empty = every allowed value);
  /// any other value given in the deck is reported as an ignored input.
  std::vector<double> simulated;
  std::vector<std::string> simulated_text;
  std::string doc;

  /// True when the engine does not act on this value (given in the deck, not defaulted).
  bool value_ignored(double x) const;
  bool text_ignored(const std::string& upper) const;
  /// The field's support flags, for docs ("" when the field is simulated for every value).
  std::string support_note() const;
};

class Predicate;  // defined in keyword/predicate.hpp

/// One card (one line of the deck in short format) or the row of a table.
struct CardSchema {
  std::string name;                 ///< label used in docs and `dump` (e.g. "1", "title", "id")
  std::vector<FieldSchema> fields;
  bool optional = false;            ///< trailing card that may be absent before the next keyword
  std::shared_ptr<const Predicate> when;  ///< condition for reading the card (null = always)
  std::string when_text;            ///< the condition as written in XML
  /// Field widths are fixed (A80 title cards): long format does not widen them.
  bool fixed_width = false;
};

/// A run of cards. `repeat` groups (and tables, which are one-card groups) repeat until the
/// next keyword line: *NODE rows, *PART heading+card pairs, *DEFINE_CURVE points.
struct CardGroup {
  std::vector<CardSchema> cards;
  bool repeat = false;
  std::string name;
};

/// A keyword option suffix (`_TITLE`, `_ID`, `_SET`, `_ELLIPSE`, ...). An option may add cards
/// that are placed before the first data card (`card` non-empty); other options only select
/// conditional cards through the predicate `OPTION(NAME)`.
struct OptionSchema {
  std::string name;                     ///< upper case, without the leading underscore
  std::vector<CardSchema> cards;        ///< cards inserted before the data cards, in order
  int order = 0;                        ///< position among pre-cards (lower first; contact: ID before MPP)
  bool ignored = false;                 ///< support="ignored": read, but the engine does not act on it
};

/// A keyword layout: the base name, aliases, options and card groups.
struct KeywordSchema {
  std::string name;                 ///< canonical name, e.g. "*MAT_ENHANCED_COMPOSITE_DAMAGE"
  std::string family;               ///< first token: "MAT", "ELEMENT", ...
  std::vector<std::string> aliases; ///< e.g. "*MAT_054", "*MAT_055"
  std::vector<OptionSchema> options;
  std::vector<CardGroup> groups;
  Support support = Support::Parsed;
  std::string id_pool;              ///< name space of the first field's ID ("" = none)
  std::string doc;
  std::string source_file;          ///< the XML file it came from
};

/// The set of known keywords, indexed by canonical name and every alias.
class SchemaRegistry {
 public:
  /// Load every *.xml under `dir` (recursively). Problems are reported into `diag`.
  static SchemaRegistry load(const std::string& dir, Diagnostics& diag);
  /// The directory holding the keyword XML files: $PONTOON_KEYWORDS, else the path compiled in.
  static std::string default_dir();
  /// The registry loaded once from default_dir(); throws pontoon::Error if it cannot be read.
  static const SchemaRegistry& builtin();

  void add(KeywordSchema k);

  /// Resolve a keyword name as written (upper case, no format suffix): finds the longest known
  /// prefix (name or alias) whose remainder is a sequence of known options of that keyword.
  /// Returns null if nothing matches; `options` receives the option names in order written.
  /// Options may contain '_' themselves. For a keyword with an ID option and no TITLE option a
  /// written `_TITLE` selects the ID card and is reported as "ID" (LS-DYNA convention).
  const KeywordSchema* resolve(const std::string& written, std::vector<std::string>& options) const;
  const KeywordSchema* find(const std::string& canonical_or_alias) const;
  const std::vector<std::unique_ptr<KeywordSchema>>& all() const { return keywords_; }

 private:
  std::vector<std::unique_ptr<KeywordSchema>> keywords_;
  std::map<std::string, const KeywordSchema*> by_name_;
};

}  // namespace pontoon::keyword
