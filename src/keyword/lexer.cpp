// SPDX-License-Identifier: MIT
/// @file
/// @brief Fortran-style number parsing and small text helpers of the keyword reader.
#include "keyword/lexer.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace pontoon::keyword {

namespace {

inline bool is_digit(char c) { return c >= '0' && c <= '9'; }
inline bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

/// Validate the Fortran real grammar and copy a from_chars-compatible spelling into `buf`.
/// Returns the length written, or 0 if `s` is not a number.
std::size_t normalise_fortran(std::string_view s, char* buf, std::size_t cap) {
  std::size_t i = 0, n = s.size(), o = 0;
  auto put = [&](char c) {
    if (o + 1 >= cap) return false;
    buf[o++] = c;
    return true;
  };
  if (i < n && (s[i] == '+' || s[i] == '-')) {
    if (s[i] == '-' && !put('-')) return 0;
    ++i;
  }
  std::size_t digits = 0;
  while (i < n && is_digit(s[i])) {
    if (!put(s[i++])) return 0;
    ++digits;
  }
  if (i < n && s[i] == '.') {
    if (!put('.')) return 0;
    ++i;
    while (i < n && is_digit(s[i])) {
      if (!put(s[i++])) return 0;
      ++digits;
    }
  }
  if (digits == 0) return 0;
  if (i == n) return o;
  // Exponent: letter form (e, E, d, D) with optional sign, or a bare sign (Fortran E format).
  char c = s[i];
  if (c == 'e' || c == 'E' || c == 'd' || c == 'D') {
    ++i;
  } else if (c != '+' && c != '-') {
    return 0;
  }
  if (!put('e')) return 0;
  if (i < n && (s[i] == '+' || s[i] == '-')) {
    if (!put(s[i++])) return 0;
  }
  std::size_t edigits = 0;
  while (i < n && is_digit(s[i])) {
    if (!put(s[i++])) return 0;
    ++edigits;
  }
  if (edigits == 0 || i != n) return 0;
  return o;
}

NumStatus classify_failure(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  if (i < s.size() && (is_alpha(s[i]) || s[i] == '_' || s[i] == '"' || s[i] == '\'')) return NumStatus::Text;
  return NumStatus::Malformed;
}

}  // namespace

const char* describe(NumStatus s) {
  switch (s) {
    case NumStatus::Ok: return "ok";
    case NumStatus::Blank: return "blank";
    case NumStatus::Text: return "text in a numeric field";
    case NumStatus::Malformed: return "unparsable number";
    case NumStatus::Range: return "number out of range";
    case NumStatus::Fraction: return "a real in an integer field";
  }
  return "?";
}

std::string to_upper(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return out;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'a' && x <= 'z') x = static_cast<char>(x - 'a' + 'A');
    if (y >= 'a' && y <= 'z') y = static_cast<char>(y - 'a' + 'A');
    if (x != y) return false;
  }
  return true;
}

NumStatus parse_real(std::string_view s, double& out) {
  if (s.empty()) return NumStatus::Blank;
  const char* b = s.data();
  const char* e = b + s.size();
  if (*b == '+') ++b;
  // Fast path: the common spellings are accepted by from_chars as they are. Guard the first
  // character so that from_chars' "inf"/"nan" spellings are not accepted.
  if (b < e && (is_digit(*b) || *b == '.' || (*b == '-' && b + 1 < e && (is_digit(b[1]) || b[1] == '.')))) {
    auto [p, ec] = std::from_chars(b, e, out, std::chars_format::general);
    if (p == e) {
      if (ec == std::errc()) return NumStatus::Ok;
      if (ec == std::errc::result_out_of_range) return NumStatus::Range;
    }
  }
  char buf[96];
  std::size_t n = normalise_fortran(s, buf, sizeof buf);
  if (n == 0) return classify_failure(s);
  auto [p, ec] = std::from_chars(buf, buf + n, out, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) return NumStatus::Range;
  if (ec != std::errc() || p != buf + n) return NumStatus::Malformed;
  return NumStatus::Ok;
}

NumStatus parse_int(std::string_view s, std::int64_t& out) {
  if (s.empty()) return NumStatus::Blank;
  const char* b = s.data();
  const char* e = b + s.size();
  if (*b == '+' && b + 1 < e && *(b + 1) != '-') ++b;
  auto [p, ec] = std::from_chars(b, e, out);
  if (p == e && ec == std::errc()) return NumStatus::Ok;
  if (p == e && ec == std::errc::result_out_of_range) return NumStatus::Range;
  double r = 0.0;
  NumStatus st = parse_real(s, r);
  if (st != NumStatus::Ok) return st;
  if (!std::isfinite(r) || std::fabs(r) >= 9.2e18) return NumStatus::Range;
  if (r != std::trunc(r)) return NumStatus::Fraction;
  out = static_cast<std::int64_t>(r);
  return NumStatus::Ok;
}

}  // namespace pontoon::keyword

namespace pontoon::keyword {

bool is_free_format_line(const CardSchema& c, std::string_view line, Format fmt) {
  std::size_t comma = line.find(',');
  if (comma == std::string_view::npos) return false;
  bool any_number = false;
  for (const auto& f : c.fields) any_number = any_number || (!f.unused && f.type != FieldType::String);
  if (!any_number) return false;
  if (fmt == Format::Free) fmt = Format::Fixed;
  for (; comma != std::string_view::npos; comma = line.find(',', comma + 1)) {
    std::size_t col = 0;
    bool in_string = false;
    for (const auto& f : c.fields) {
      std::size_t w = static_cast<std::size_t>(field_width(c, f, fmt));
      if (comma >= col && comma < col + w) {
        in_string = !f.unused && f.type == FieldType::String;
        break;
      }
      col += w;
    }
    if (!in_string) return true;
  }
  return false;
}

}  // namespace pontoon::keyword
