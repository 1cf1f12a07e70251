// SPDX-License-Identifier: MIT
/// @file
/// @brief A read deck: every keyword block in input order, with the include tree flattened.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "keyword/record.hpp"

namespace pontoon::keyword {

/// A *PARAMETER value after evaluation.
struct Parameter {
  char type = 'R';         ///< 'R' real, 'I' integer, 'C' character
  double number = 0.0;
  std::string text;
  SourceLoc loc;
};

class Deck {
 public:
  std::string title;                       ///< *TITLE
  std::vector<Record> records;             ///< in input order, includes expanded in place
  std::map<std::string, Parameter> parameters;  ///< by name (as written)

  const std::vector<std::string>& files() const { return files_; }
  std::uint32_t add_file(std::string path);
  const std::string& file(std::uint32_t i) const { return files_[i]; }

  const std::vector<std::string>& strings() const { return strings_; }
  std::uint32_t add_string(std::string s);
  const std::string& string(std::uint32_t i) const { return strings_[i]; }

  SourceLoc loc(const Record& r) const { return {files_[r.file], static_cast<int>(r.line)}; }
  CardView card(const Record& r, std::size_t k) const { return CardView(*this, r, k); }

 private:
  std::vector<std::string> files_;
  std::vector<std::string> strings_;
};

struct ReadOptions {
  bool strict = false;   ///< unknown keywords are errors, not warnings
};

/// Read a deck file (and everything it includes) against a schema registry. Never throws for
/// bad input: every problem goes into `diag` with file, line, keyword and field.
Deck read_deck(const std::string& path, const SchemaRegistry& schemas, Diagnostics& diag,
               const ReadOptions& opts = {});
/// Same, from text held in memory; `name` is used as the file name in messages and as the base
/// for relative includes (its directory).
Deck read_deck_text(const std::string& text, const std::string& name, const SchemaRegistry& schemas,
                    Diagnostics& diag, const ReadOptions& opts = {});

}  // namespace pontoon::keyword
