// SPDX-License-Identifier: MIT
/// @file
/// @brief Every layout in keywords/: blank fields read back as their defaults, and a block with
/// a distinct value in every field (every option, two rows of each repeat group, conditional
/// cards whose condition holds) reads back exactly, also after writing it in fixed, long and
/// free format. Conditional cards whose condition the plain sentinels do not satisfy get a
/// block of their own, with values taken from the numbers in the condition.
///
/// Blocks are generated from the schema itself, so a new XML file is covered without new code.
/// The reader directives (*KEYWORD, *TITLE, *INCLUDE*, *PARAMETER*, *COMMENT, *END) are not
/// written back by the writer; they have their own tests in test_directives.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "keyword/deck.hpp"
#include "keyword/predicate.hpp"
#include "keyword/schema.hpp"
#include "keyword/writer.hpp"
#include "kw_registry.hpp"

using namespace pontoon;
using namespace pontoon::keyword;

namespace {

/// The value a field is expected to hold after reading.
struct Expected {
  Value::Kind kind = Value::Kind::Blank;
  std::int64_t i = 0;
  double r = 0.0;
  std::string s;
  bool defaulted = false;
};

struct ExpectedCard {
  const CardSchema* schema = nullptr;
  std::vector<Expected> values;  // one per schema field (unused gaps: Blank)
};

/// A generated block: its text (fixed format) and what reading it must give.
struct Block {
  std::string keyword_line;
  std::vector<std::string> options;
  std::vector<std::string> lines;
  std::vector<ExpectedCard> cards;
  std::string text() const {
    std::string t = keyword_line + "\n";
    for (const auto& l : lines) t += l + "\n";
    return t;
  }
};

/// Field values generated so far, for the `when` conditions of later cards (same lookup rule
/// as the reader: the latest card holding the field, else the field's schema default).
class GenContext final : public PredicateContext {
 public:
  GenContext(const KeywordSchema& ks, const std::vector<std::string>& opts, const Block& b)
      : ks_(ks), opts_(opts), b_(b) {}
  std::optional<PredicateValue> field(std::string_view name) const override {
    for (auto it = b_.cards.rbegin(); it != b_.cards.rend(); ++it) {
      const auto& fs = it->schema->fields;
      for (std::size_t k = 0; k < fs.size(); ++k)
        if (!fs[k].unused && fs[k].name == name) return to_value(fs[k], it->values[k]);
    }
    auto from = [&](const CardSchema& c) -> std::optional<PredicateValue> {
      for (const auto& f : c.fields)
        if (!f.unused && f.name == name) return to_value(f, Expected{});
      return std::nullopt;
    };
    for (const auto& o : ks_.options)
      for (const auto& c : o.cards)
        if (auto v = from(c)) return v;
    for (const auto& g : ks_.groups)
      for (const auto& c : g.cards)
        if (auto v = from(c)) return v;
    return std::nullopt;
  }
  bool option(std::string_view name) const override {
    for (const auto& o : opts_)
      if (o == name) return true;
    return false;
  }
  std::optional<std::string_view> next_line() const override {
    if (!next_) return std::nullopt;
    return *next_;
  }
  void set_next_line(const std::string* l) { next_ = l; }

 private:
  static PredicateValue to_value(const FieldSchema& f, const Expected& e) {
    PredicateValue p;
    switch (e.kind) {
      case Value::Kind::Int: p.number = static_cast<double>(e.i); break;
      case Value::Kind::Real: p.number = e.r; break;
      case Value::Kind::String: p.is_text = true; p.text = e.s; break;
      case Value::Kind::Blank:
        if (f.type == FieldType::String) {
          p.is_text = true;
          p.text = f.default_text.value_or("");
        } else {
          p.number = f.default_number.value_or(0.0);
        }
        break;
    }
    return p;
  }
  const KeywordSchema& ks_;
  const std::vector<std::string>& opts_;
  const Block& b_;
  const std::string* next_ = nullptr;
};

Expected default_of(const FieldSchema& f) {
  Expected e;
  if (f.unused) return e;
  if (f.type == FieldType::String) {
    if (f.default_text) e.kind = Value::Kind::String, e.s = *f.default_text, e.defaulted = true;
  } else if (f.default_number) {
    e.defaulted = true;
    if (f.type == FieldType::Int) e.kind = Value::Kind::Int, e.i = static_cast<std::int64_t>(*f.default_number);
    else e.kind = Value::Kind::Real, e.r = *f.default_number;
  }
  return e;
}

std::string pad_right(std::string s, int w) {
  if (static_cast<int>(s.size()) < w) s.insert(0, static_cast<std::size_t>(w) - s.size(), ' ');
  return s;
}
std::string pad_left(std::string s, int w) {
  if (static_cast<int>(s.size()) < w) s.append(static_cast<std::size_t>(w) - s.size(), ' ');
  return s;
}

/// A value for field `f` different from its default; `k` makes it distinct within the block.
/// Returns the text written and fills `e`.
std::string sentinel(const FieldSchema& f, int k, Expected& e) {
  const int w = f.width;
  switch (f.type) {
    case FieldType::Int: {
      std::int64_t v = 10 + k;
      if (!f.allowed.empty()) {
        // An allowed value other than the default, chosen by k among the candidates.
        std::vector<double> cand;
        for (double a : f.allowed)
          if (!f.default_number || a != *f.default_number) cand.push_back(a);
        if (cand.empty()) cand = f.allowed;
        v = static_cast<std::int64_t>(cand[static_cast<std::size_t>(k) % cand.size()]);
      } else {
        while (f.default_number && static_cast<double>(v) == *f.default_number) ++v;
        if (static_cast<int>(std::to_string(v).size()) > w) v = 1 + k % 9;
      }
      e.kind = Value::Kind::Int;
      e.i = v;
      return pad_right(std::to_string(v), w);
    }
    case FieldType::Real: {
      std::string t;
      if (!f.allowed.empty()) {
        std::vector<double> cand;
        for (double a : f.allowed)
          if (!f.default_number || a != *f.default_number) cand.push_back(a);
        if (cand.empty()) cand = f.allowed;
        double a = cand[static_cast<std::size_t>(k) % cand.size()];
        t = format_real(a, w);
      } else {
        // 1.25e-3 * (k + 1), written as an exact decimal: "250e-5".
        int m = 125 * (k + 1);
        t = std::to_string(m) + "e-5";
        if (f.default_number && std::strtod(t.c_str(), nullptr) == *f.default_number) t = std::to_string(m + 1) + "e-5";
        if (static_cast<int>(t.size()) > w) t = std::string("0.") + static_cast<char>('1' + k % 9);
      }
      e.kind = Value::Kind::Real;
      e.r = std::strtod(t.c_str(), nullptr);
      return pad_right(t, w);
    }
    case FieldType::String: {
      std::string t;
      if (!f.allowed_text.empty()) {
        std::vector<std::string> cand;
        for (const auto& a : f.allowed_text)
          if (!f.default_text || a != *f.default_text) cand.push_back(a);
        if (cand.empty()) cand = f.allowed_text;
        t = cand[static_cast<std::size_t>(k) % cand.size()];
      } else {
        t = std::to_string(k);
        t.insert(t.begin(), 'S');
        if (static_cast<int>(t.size()) > w) t = std::string(1, static_cast<char>('A' + k % 26));
      }
      e.kind = Value::Kind::String;
      e.s = t;
      return pad_left(t, w);
    }
  }
  return {};
}

bool needs_ampersand(const CardSchema& c) {
  return c.when && c.when_text.find("NEXT_LINE_STARTS_WITH('&')") != std::string::npos;
}

/// Generates one block for keyword `ks` with options `opts`.
/// `full`: every field holds a sentinel, optional cards are present and repeat groups have
/// two rows. Otherwise every field is blank (required fields hold a sentinel), optional cards
/// are absent and repeat groups have one row.
class Generator {
 public:
  Generator(const KeywordSchema& ks, std::vector<std::string> opts, bool full,
            std::map<std::string, double> overrides = {})
      : ks_(ks), full_(full), overrides_(std::move(overrides)) {
    b_.options = std::move(opts);
    b_.keyword_line = ks.name;
    for (const auto& o : b_.options) b_.keyword_line += "_" + o;
  }

  Block run() {
    GenContext ctx(ks_, b_.options, b_);
    std::vector<const OptionSchema*> pre;
    for (const auto& o : ks_.options)
      for (const auto& on : b_.options)
        if (o.name == on && !o.cards.empty()) pre.push_back(&o);
    std::stable_sort(pre.begin(), pre.end(), [](auto* a, auto* b) { return a->order < b->order; });
    for (const OptionSchema* o : pre)
      for (const auto& c : o->cards) card(c, ctx);
    for (const auto& g : ks_.groups) {
      if (stop_) break;
      const int rows = g.repeat ? (full_ ? 2 : 1) : 1;
      for (int r = 0; r < rows && !stop_; ++r)
        for (const auto& c : g.cards) {
          if (!g.repeat && c.optional && !full_) {
            stop_ = true;
            break;
          }
          card(c, ctx);
        }
    }
    return b_;
  }

 private:
  void card(const CardSchema& c, GenContext& ctx) {
    ExpectedCard ec;
    ec.schema = &c;
    std::string line;
    const bool amp = needs_ampersand(c);
    for (std::size_t k = 0; k < c.fields.size(); ++k) {
      const FieldSchema& f = c.fields[k];
      Expected e;
      if (f.unused) {
        line += (amp && k == 0 && f.width == 1) ? std::string("&") : std::string(static_cast<std::size_t>(f.width), ' ');
      } else if (auto it = overrides_.find(f.name); it != overrides_.end() && f.type != FieldType::String) {
        // A value chosen to make a later card's condition hold.
        std::string t;
        if (f.type == FieldType::Int) {
          e.kind = Value::Kind::Int;
          e.i = static_cast<std::int64_t>(it->second);
          t = std::to_string(e.i);
        } else {
          t = format_real(it->second, f.width);
          e.kind = Value::Kind::Real;
          e.r = std::strtod(t.c_str(), nullptr);
        }
        line += pad_right(t, f.width);
        ++counter_;
      } else if (full_ || f.required) {
        line += sentinel(f, counter_++, e);
      } else {
        e = default_of(f);
        line += std::string(static_cast<std::size_t>(f.width), ' ');
      }
      ec.values.push_back(e);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if (c.when) {
      ctx.set_next_line(&line);
      const bool ok = c.when->evaluate(ctx);
      ctx.set_next_line(nullptr);
      if (!ok) return;  // the reader skips it: nothing written
    }
    b_.lines.push_back(line);
    b_.cards.push_back(std::move(ec));
  }

  const KeywordSchema& ks_;
  bool full_;
  std::map<std::string, double> overrides_;
  Block b_;
  int counter_ = 0;
  bool stop_ = false;
};

bool is_directive(const KeywordSchema& ks) {
  const std::string& n = ks.name;
  return n == "*KEYWORD" || n == "*TITLE" || n == "*COMMENT" || n == "*END" || n.rfind("*INCLUDE", 0) == 0 ||
         n.rfind("*PARAMETER", 0) == 0 || n == "*DEFINE_TRANSFORMATION";
}

std::string messages(const Diagnostics& d) {
  std::string s;
  for (const auto& x : d.items()) s += x.to_string() + "\n";
  return s;
}

enum class Tol { Exact, Fixed };

/// Compares the only non-directive record of `deck` with the block's expectation.
void expect_block(const Deck& deck, const Block& b, Tol tol, const std::string& how) {
  std::vector<const Record*> recs;
  for (const auto& r : deck.records)
    if (!r.directive) recs.push_back(&r);
  ASSERT_EQ(recs.size(), 1u) << how;
  const Record& rec = *recs[0];
  ASSERT_NE(rec.schema, nullptr) << how;
  EXPECT_EQ(rec.options, b.options) << how;
  ASSERT_EQ(rec.cards.size(), b.cards.size()) << how << ": card count";
  for (std::size_t c = 0; c < b.cards.size(); ++c) {
    ASSERT_EQ(rec.cards[c].schema, b.cards[c].schema)
        << how << ": card " << c << " is " << rec.cards[c].schema->name << ", expected " << b.cards[c].schema->name;
    const auto& fs = b.cards[c].schema->fields;
    for (std::size_t f = 0; f < fs.size(); ++f) {
      if (fs[f].unused) continue;
      const Value& v = rec.values[rec.cards[c].first + f];
      const Expected& e = b.cards[c].values[f];
      const std::string where = how + ": card " + b.cards[c].schema->name + " field " + fs[f].name;
      ASSERT_EQ(static_cast<int>(v.kind), static_cast<int>(e.kind)) << where;
      EXPECT_EQ(v.defaulted, e.defaulted) << where;
      switch (e.kind) {
        case Value::Kind::Int: EXPECT_EQ(v.i, e.i) << where; break;
        case Value::Kind::Real:
          if (tol == Tol::Exact || e.defaulted) {
            EXPECT_EQ(v.r, e.r) << where;
          } else {
            // Fixed format: the best precision that fits the field (writer.hpp); the sentinels
            // have at most 5 significant digits, which fit every width used.
            EXPECT_NEAR(v.r, e.r, std::fabs(e.r) * 1e-12) << where;
          }
          break;
        case Value::Kind::String: EXPECT_EQ(deck.string(v.s), e.s) << where; break;
        case Value::Kind::Blank: break;
      }
    }
  }
}

/// Read the block, compare, write it in fixed / long / free format, read again, compare.
void check_block(const SchemaRegistry& reg, const Block& b, const std::string& what) {
  const std::string text = "*KEYWORD\n" + b.text() + "*END\n";
  Diagnostics d;
  Deck deck = read_deck_text(text, "generated.k", reg, d);
  EXPECT_EQ(d.items().size(), 0u) << what << "\n" << messages(d) << text;
  expect_block(deck, b, Tol::Exact, what + " (read)");
  if (::testing::Test::HasFatalFailure()) {
    ADD_FAILURE() << text;
    return;
  }
  for (Format fmt : {Format::Fixed, Format::Long, Format::Free}) {
    const char* name = fmt == Format::Fixed ? "fixed" : fmt == Format::Long ? "long" : "free";
    std::ostringstream out;
    write_deck(deck, out, fmt);
    Diagnostics d2;
    Deck back = read_deck_text(out.str(), "written.k", reg, d2);
    EXPECT_EQ(d2.items().size(), 0u) << what << " written " << name << "\n" << messages(d2) << out.str();
    expect_block(back, b, fmt == Format::Fixed ? Tol::Fixed : Tol::Exact, what + " (written " + name + ")");
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "input:\n" << text << "written " << name << ":\n" << out.str();
      return;
    }
  }
}

class EveryKeyword : public ::testing::TestWithParam<std::string> {
 protected:
  const SchemaRegistry& reg() { return kwtest::shipped(); }
  const KeywordSchema& ks() { return *reg().find(GetParam()); }
};

TEST_P(EveryKeyword, BlankFieldsReadAsDefaults) {
  const KeywordSchema& k = ks();
  if (is_directive(k)) GTEST_SKIP() << "reader directive: see test_directives.cpp";
  check_block(reg(), Generator(k, {}, false).run(), k.name + " blank");
}

TEST_P(EveryKeyword, SentinelsRoundTrip) {
  const KeywordSchema& k = ks();
  if (is_directive(k)) GTEST_SKIP() << "reader directive: see test_directives.cpp";
  check_block(reg(), Generator(k, {}, true).run(), k.name);
  for (const auto& o : k.options) {
    if (HasFailure()) return;
    check_block(reg(), Generator(k, {o.name}, true).run(), k.name + "_" + o.name);
  }
}

/// Option variants generated for a keyword: none, then each option alone.
std::vector<std::vector<std::string>> variants(const KeywordSchema& k) {
  std::vector<std::vector<std::string>> v{{}};
  for (const auto& o : k.options) v.push_back({o.name});
  return v;
}

bool has_card(const Block& b, const CardSchema* c) {
  for (const auto& x : b.cards)
    if (x.schema == c) return true;
  return false;
}

/// A block that holds conditional card `c`: the fields its condition names are given values
/// built from the numbers in the condition (n, n + 1, n - 1, -1 - |n|), all combinations tried.
std::optional<Block> block_with(const KeywordSchema& k, const CardSchema& c) {
  std::vector<double> nums;
  const std::string& w = c.when_text;
  for (std::size_t i = 0; i < w.size();) {
    if (std::isdigit(static_cast<unsigned char>(w[i])) && (i == 0 || !std::isalpha(static_cast<unsigned char>(w[i - 1])))) {
      char* end = nullptr;
      double n = std::strtod(w.c_str() + i, &end);
      for (double x : {n, n + 1, n - 1, -1 - std::fabs(n)})
        if (std::find(nums.begin(), nums.end(), x) == nums.end()) nums.push_back(x);
      i = static_cast<std::size_t>(end - w.c_str());
    } else {
      ++i;
    }
  }
  const std::vector<std::string>& fields = c.when->fields();
  if (fields.empty() || nums.empty()) return std::nullopt;
  std::vector<std::size_t> idx(fields.size(), 0);
  for (;;) {
    std::map<std::string, double> ov;
    for (std::size_t f = 0; f < fields.size(); ++f) ov[fields[f]] = nums[idx[f]];
    for (const auto& v : variants(k)) {
      Block b = Generator(k, v, true, ov).run();
      if (has_card(b, &c)) return b;
    }
    std::size_t f = 0;
    while (f < idx.size() && ++idx[f] == nums.size()) idx[f++] = 0;
    if (f == idx.size()) return std::nullopt;
  }
}

/// Conditional cards that the plain sentinel blocks leave out, generated with values that make
/// their condition hold, then read and round-tripped like the others.
TEST_P(EveryKeyword, ConditionalCardsRoundTrip) {
  const KeywordSchema& k = ks();
  if (is_directive(k)) GTEST_SKIP() << "reader directive: see test_directives.cpp";
  std::set<const CardSchema*> seen;
  for (const auto& v : variants(k))
    for (const auto& c : Generator(k, v, true).run().cards) seen.insert(c.schema);
  int done = 0;
  auto visit = [&](const CardSchema& c) {
    if (!c.when || seen.count(&c) || HasFailure()) return;
    std::optional<Block> b = block_with(k, c);
    ASSERT_TRUE(b.has_value()) << k.name << ": no generated values make card " << c.name << " (" << c.when_text
                               << ") present";
    for (const auto& x : b->cards) seen.insert(x.schema);
    check_block(reg(), *b, k.name + " with card " + c.name + " (" + c.when_text + ")");
    ++done;
  };
  for (const auto& o : k.options)
    for (const auto& c : o.cards) visit(c);
  for (const auto& g : k.groups)
    for (const auto& c : g.cards) visit(c);
  if (done == 0 && !HasFailure()) SUCCEED() << "every conditional card is in the sentinel blocks";
}

std::vector<std::string> all_names() {
  std::vector<std::string> v;
  for (const auto& k : kwtest::shipped().all()) v.push_back(k->name);
  return v;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& p) {
  std::string s;
  for (char c : p.param)
    if (std::isalnum(static_cast<unsigned char>(c))) s += c;
    else if (c == '_') s += '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Keywords, EveryKeyword, ::testing::ValuesIn(all_names()), test_name);

TEST(EveryKeywordRegistry, LoadsAllFilesWithoutErrors) {
  EXPECT_FALSE(kwtest::shipped_diagnostics().has_errors()) << messages(kwtest::shipped_diagnostics());
  EXPECT_GT(kwtest::shipped().all().size(), 100u);
}

}  // namespace
