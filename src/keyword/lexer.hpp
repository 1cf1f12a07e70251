// SPDX-License-Identifier: MIT
/// @file
/// @brief Low-level text helpers of the keyword reader: line splitting, trimming and
///        Fortran-style number parsing (no allocation on the common path).
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "keyword/record.hpp"
#include "keyword/schema.hpp"

namespace pontoon::keyword {

/// Outcome of parsing one numeric field.
enum class NumStatus : std::uint8_t {
  Ok,
  Blank,      ///< empty or only blanks
  Text,       ///< starts with a letter: text where a number is expected
  Malformed,  ///< looks like a number but is not one (`1.2.3`, `1e`, `--1`)
  Range,      ///< a number too large for the field type
  Fraction,   ///< a real with a non-zero fraction in an integer field
};

/// Human-readable description of a failed NumStatus ("text in a numeric field", ...).
const char* describe(NumStatus s);

inline bool is_blank_char(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\0'; }

/// Strip blanks (space, tab, CR, NUL) at both ends.
inline std::string_view trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && is_blank_char(s[b])) ++b;
  while (e > b && is_blank_char(s[e - 1])) --e;
  return s.substr(b, e - b);
}
inline std::string_view trim_right(std::string_view s) {
  std::size_t e = s.size();
  while (e > 0 && is_blank_char(s[e - 1])) --e;
  return s.substr(0, e);
}

/// ASCII upper case copy.
std::string to_upper(std::string_view s);
/// ASCII case-insensitive equality.
bool iequals(std::string_view a, std::string_view b);

/// Parse a trimmed Fortran-style real: `1`, `1.`, `.5`, `-1.5e3`, `1.0D5`, `1.0+5`, `3.5-10`.
NumStatus parse_real(std::string_view s, double& out);
/// Parse a trimmed integer. A real with a zero fraction (`5.0`, `1e3`) is accepted;
/// `5.5` gives NumStatus::Fraction.
NumStatus parse_int(std::string_view s, std::int64_t& out);

/// Walks the lines of a text buffer: `\n`, `\r\n` or `\r` (old Mac) endings, 1-based numbers.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  /// Next line without its end-of-line characters; false at the end of the buffer.
  bool next(std::string_view& line, std::uint32_t& number) {
    if (pos_ >= text_.size()) return false;
    const char* base = text_.data() + pos_;
    std::size_t rest = text_.size() - pos_;
    // The next LF is remembered: a CR-only file must not be scanned to its end for every line.
    if (nl_ == kUnknown || nl_ < pos_) {
      const void* f = std::memchr(base, '\n', rest);
      nl_ = f ? pos_ + static_cast<std::size_t>(static_cast<const char*>(f) - base) : text_.size();
    }
    const bool nl = nl_ < text_.size();
    std::size_t len = nl_ - pos_;
    std::size_t eol = nl ? 1 : 0;
    // A CR ends the line too: before the LF (CRLF) or alone (CR-only files).
    if (const void* cr = std::memchr(base, '\r', len)) {
      const std::size_t at = static_cast<std::size_t>(static_cast<const char*>(cr) - base);
      eol = at + 1 == len && nl ? 2 : 1;
      len = at;
    }
    pos_ += len + eol;
    line = std::string_view(base, len);
    number = ++line_;
    return true;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  static constexpr std::size_t kUnknown = static_cast<std::size_t>(-1);
  std::size_t nl_ = kUnknown;  ///< position of the next LF at or after pos_ (text size: none)
  std::uint32_t line_ = 0;
};

/// Columns of a field in the given format: long widens fields to at least 20, i10 widens
/// fields narrower than 10 to 10; `fixed_width` cards keep their widths. Free format: 0.
inline int field_width(const CardSchema& c, const FieldSchema& f, Format fmt) {
  if (c.fixed_width) return f.width;
  switch (fmt) {
    case Format::Long: return f.width < 20 ? 20 : f.width;
    case Format::I10: return f.width < 10 ? 10 : f.width;
    case Format::Free: return 0;
    case Format::Fixed: break;
  }
  return f.width;
}

/// Number of comma-separated positions an <unused> gap takes in free format (one per 10 columns).
inline int unused_slots(const FieldSchema& f) { return f.width >= 20 ? f.width / 10 : 1; }

/// Whether a data line of card `c` is written in comma free format: it holds a comma that does
/// not fall inside the columns of a string field of the fixed layout. Cards made only of string
/// fields (titles, file names) are never free format.
bool is_free_format_line(const CardSchema& c, std::string_view line, Format fmt);

}  // namespace pontoon::keyword
