// SPDX-License-Identifier: MIT
/// @file
/// @brief Normalised keyword output in fixed, long, i10 or comma free format.
#include "keyword/writer.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fmt/format.h>

#include "keyword/lexer.hpp"

namespace pontoon::keyword {

namespace {

/// Shorten to_chars output: "1e+20" -> "1e20", "1e-05" -> "1e-5", "0.5" -> ".5" (optional).
std::string compact(std::string s, bool drop_leading_zero) {
  std::size_t e = s.find('e');
  if (e != std::string::npos) {
    std::string mant = s.substr(0, e), ex = s.substr(e + 1);
    bool neg = !ex.empty() && ex[0] == '-';
    if (!ex.empty() && (ex[0] == '+' || ex[0] == '-')) ex.erase(0, 1);
    while (ex.size() > 1 && ex[0] == '0') ex.erase(0, 1);
    s = mant + "e" + (neg ? "-" : "") + ex;
  }
  if (drop_leading_zero) {
    if (s.rfind("0.", 0) == 0) s.erase(0, 1);
    else if (s.rfind("-0.", 0) == 0) s.erase(1, 1);
  }
  return s;
}

std::string to_chars_str(double v, std::chars_format f, int precision) {
  char buf[64];
  auto r = precision < 0 ? std::to_chars(buf, buf + sizeof buf, v, f) : std::to_chars(buf, buf + sizeof buf, v, f, precision);
  return std::string(buf, r.ptr);
}

/// Mark a real as real: "100" -> "100." (fits permitting).
std::string with_point(std::string s) {
  if (s.find_first_of(".eEn") == std::string::npos) s += '.';
  return s;
}

bool fits(const std::string& s, int width) { return width <= 0 || static_cast<int>(s.size()) <= width; }

bool is_directive_free(const CardSchema& c) {
  for (const auto& f : c.fields)
    if (!f.unused && f.type != FieldType::String) return true;
  return false;
}

/// The text a card's data line must start with when the card is recognised by its text
/// (`when="NEXT_LINE_STARTS_WITH('&')"`: the second _MPP contact card); "" for other cards.
/// The marker sits in the card's leading <unused> columns, which hold no value to write.
std::string line_marker(const CardSchema& c) {
  if (!c.when || c.fields.empty() || !c.fields[0].unused) return {};
  std::string up = c.when_text;
  for (char& ch : up) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  const std::string key = "NEXT_LINE_STARTS_WITH";
  std::size_t p = up.find(key);
  if (p == std::string::npos) return {};
  p = c.when_text.find_first_of("'\"", p + key.size());
  if (p == std::string::npos) return {};
  std::size_t e = c.when_text.find(c.when_text[p], p + 1);
  if (e == std::string::npos) return {};
  std::string m = c.when_text.substr(p + 1, e - p - 1);
  if (static_cast<int>(m.size()) > c.fields[0].width) return {};
  return m;
}

}  // namespace

std::string format_real(double v, int width) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "1e308" : "-1e308");
  if (v == 0.0) return std::signbit(v) ? "-0." : "0.";
  std::string s = compact(to_chars_str(v, std::chars_format::general, -1), false);
  std::string p = with_point(s);
  if (fits(p, width)) return p;
  if (fits(s, width)) return s;
  std::string t = compact(s, true);
  if (fits(t, width)) return t;
  // Not representable exactly in the width: the most precise spelling that fits.
  for (int prec = 17; prec >= 1; --prec) {
    for (auto f : {std::chars_format::general, std::chars_format::scientific}) {
      std::string c = compact(to_chars_str(v, f, prec), true);
      // Trim zeros of the mantissa the fixed precision may have left ("1.500e5").
      std::size_t e = c.find('e');
      std::string mant = c.substr(0, e), ex = e == std::string::npos ? "" : c.substr(e);
      if (mant.find('.') != std::string::npos) {
        while (!mant.empty() && mant.back() == '0') mant.pop_back();
      }
      c = mant + ex;
      if (fits(c, width)) return c;
    }
  }
  return s;
}

std::string format_value(const Deck& deck, const Value& v) {
  if (v.defaulted) return {};
  switch (v.kind) {
    case Value::Kind::Blank: return {};
    case Value::Kind::Int: return std::to_string(v.i);
    case Value::Kind::Real: return format_real(v.r, 0);
    case Value::Kind::String: return deck.string(v.s);
  }
  return {};
}

namespace {

/// Text of one field for the given column width (0 = free format).
std::string field_text(const Deck& deck, const FieldSchema& f, const Value& v, int width) {
  if (f.unused || v.defaulted) return {};
  switch (v.kind) {
    case Value::Kind::Blank: return {};
    case Value::Kind::Int:
      if (f.type == FieldType::Real) return format_real(static_cast<double>(v.i), width);
      return std::to_string(v.i);
    case Value::Kind::Real:
      if (f.type == FieldType::Int) return std::to_string(static_cast<std::int64_t>(v.r));
      return format_real(v.r, width);
    case Value::Kind::String: return deck.string(v.s);
  }
  return {};
}

/// Whether every integer and text of the record fits its columns in `fmt`.
bool record_fits(const Deck& deck, const Record& rec, Format fmt) {
  for (const auto& card : rec.cards) {
    const CardSchema& c = *card.schema;
    for (std::size_t k = 0; k < c.fields.size(); ++k) {
      const FieldSchema& f = c.fields[k];
      const Value& v = rec.values[card.first + k];
      if (f.unused || v.defaulted || v.kind == Value::Kind::Blank || v.kind == Value::Kind::Real) continue;
      int w = field_width(c, f, fmt);
      std::string t = field_text(deck, f, v, w);
      if (static_cast<int>(t.size()) > w && !(c.fixed_width && v.kind == Value::Kind::String)) return false;
    }
  }
  return true;
}

void write_card_fixed(const Deck& deck, const Record& rec, const Card& card, Format fmt, std::string& line) {
  const CardSchema& c = *card.schema;
  for (std::size_t k = 0; k < c.fields.size(); ++k) {
    const FieldSchema& f = c.fields[k];
    const int w = field_width(c, f, fmt);
    std::string t = field_text(deck, f, rec.values[card.first + k], w);
    if (static_cast<int>(t.size()) > w) t.resize(static_cast<std::size_t>(w));  // fixed_width text only
    const std::size_t pad = static_cast<std::size_t>(w) - t.size();
    if (f.type == FieldType::String) {
      line += t;
      line.append(pad, ' ');
    } else {
      line.append(pad, ' ');
      line += t;
    }
  }
  const std::string m = line_marker(c);
  if (!m.empty()) line.replace(0, m.size(), m);  // the leading gap is at least as wide
}

/// Comma line for the card, or "" if the card cannot be written in free format.
std::string card_free(const Deck& deck, const Record& rec, const Card& card) {
  const CardSchema& c = *card.schema;
  if (!is_directive_free(c)) return {};
  std::vector<std::string> slots;
  for (std::size_t k = 0; k < c.fields.size(); ++k) {
    const FieldSchema& f = c.fields[k];
    if (f.unused) {
      for (int s = 0; s < unused_slots(f); ++s) slots.emplace_back();
      continue;
    }
    std::string t = field_text(deck, f, rec.values[card.first + k], 0);
    if (t.find(',') != std::string::npos && k + 1 != c.fields.size()) return {};
    slots.push_back(std::move(t));
  }
  const std::string m = line_marker(c);
  if (!m.empty()) slots[0] = m;  // the leading gap
  while (!slots.empty() && slots.back().empty()) slots.pop_back();
  std::string line;
  for (std::size_t k = 0; k < slots.size(); ++k) {
    if (k) line += ',';
    line += slots[k];
  }
  if (line.find(',') == std::string::npos) line += ',';
  if (!is_free_format_line(c, line, Format::Fixed)) return {};
  return line;
}

void rstrip(std::string& s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
}

}  // namespace

void write_record(const Deck& deck, const Record& rec, std::ostream& out, Format fmt) {
  if (!rec.schema) {
    // Unknown keyword: its lines as read, with a suffix if the deck format differs.
    std::string kw = rec.written_as;
    if (rec.format != fmt && rec.format != Format::Free) {
      if (rec.format == Format::Long) kw += "+";
      else if (rec.format == Format::I10) kw += "%";
      else if (fmt != Format::Free) kw += "-";
    }
    out << kw << '\n';
    for (const auto& l : rec.raw_lines) out << l << '\n';
    return;
  }
  std::string kw = rec.schema->name;
  for (const auto& o : rec.options) kw += "_" + o;
  Format use = fmt;            // format of the cards
  Format fixed_use = fmt;      // format of cards that cannot be written free
  if (fmt == Format::Fixed || fmt == Format::I10) {
    if (!record_fits(deck, rec, fmt)) {
      use = fixed_use = Format::Long;
      kw += "+";
    }
  } else if (fmt == Format::Free) {
    fixed_use = Format::Fixed;
    bool all_free = true;
    for (const auto& card : rec.cards) all_free = all_free && !card_free(deck, rec, card).empty();
    if (!all_free && !record_fits(deck, rec, Format::Fixed)) {
      fixed_use = Format::Long;
      kw += "+";
    }
  }
  out << kw << '\n';
  std::string line;
  for (const auto& card : rec.cards) {
    line.clear();
    if (use == Format::Free) line = card_free(deck, rec, card);
    if (line.empty()) {
      write_card_fixed(deck, rec, card, fixed_use, line);
      rstrip(line);
    }
    out << line << '\n';
  }
}

void write_deck(const Deck& deck, std::ostream& out, Format fmt) {
  out << "*KEYWORD";
  if (fmt == Format::Long) out << " LONG=Y";
  if (fmt == Format::I10) out << " I10=Y";
  out << '\n';
  if (!deck.title.empty()) out << "*TITLE\n" << deck.title << '\n';
  for (const auto& rec : deck.records) {
    if (rec.directive) continue;
    write_record(deck, rec, out, fmt);
  }
  out << "*END\n";
}

}  // namespace pontoon::keyword
