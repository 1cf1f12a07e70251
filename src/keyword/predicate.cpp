// SPDX-License-Identifier: MIT
/// @file
/// @brief Parser and evaluator of `when` predicates (see predicate.hpp for the grammar).
#include "keyword/predicate.hpp"

#include <cmath>
#include <fmt/format.h>

#include "keyword/lexer.hpp"

namespace pontoon::keyword {

struct Predicate::Node {
  enum class Op { Number, Text, Field, Option, Abs, Neg, Not, And, Or, Cmp, In, LineStarts, LineLength };
  Op op = Op::Number;
  double number = 0.0;
  std::string text;          ///< text literal, field name, option name, or comparison operator
  bool negate_in = false;
  std::vector<std::unique_ptr<Node>> kids;
};

namespace {

using Node = Predicate::Node;

struct Token {
  enum class Kind { End, Number, Text, Ident, Sym } kind = Kind::End;
  std::string text;
  double number = 0.0;
};

bool ident_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

}  // namespace

class PredicateParser {
 public:
  PredicateParser(std::string_view s, Predicate& p) : s_(s), p_(p) {}

  std::unique_ptr<Node> run(std::string& error) {
    advance();
    auto n = parse_or();
    if (ok_ && tok_.kind != Token::Kind::End) fail(fmt::format("unexpected '{}'", tok_.text));
    if (!ok_) {
      error = err_;
      return nullptr;
    }
    return n;
  }

 private:
  void fail(std::string m) {
    if (ok_) err_ = std::move(m);
    ok_ = false;
  }

  void advance() {
    while (pos_ < s_.size() && is_blank_char(s_[pos_])) ++pos_;
    tok_ = Token{};
    if (pos_ >= s_.size()) return;
    char c = s_[pos_];
    if ((c >= '0' && c <= '9') || (c == '.' && pos_ + 1 < s_.size() && s_[pos_ + 1] >= '0' && s_[pos_ + 1] <= '9')) {
      std::size_t b = pos_;
      while (pos_ < s_.size() && ((s_[pos_] >= '0' && s_[pos_] <= '9') || s_[pos_] == '.')) ++pos_;
      if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
        std::size_t save = pos_++;
        if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
        if (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') {
          while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') ++pos_;
        } else {
          pos_ = save;
        }
      }
      tok_.kind = Token::Kind::Number;
      tok_.text = std::string(s_.substr(b, pos_ - b));
      if (parse_real(tok_.text, tok_.number) != NumStatus::Ok) fail(fmt::format("bad number '{}'", tok_.text));
      return;
    }
    if (c == '\'' || c == '"') {
      std::size_t e = s_.find(c, pos_ + 1);
      if (e == std::string_view::npos) {
        fail("unterminated string");
        pos_ = s_.size();
        return;
      }
      tok_.kind = Token::Kind::Text;
      tok_.text = std::string(s_.substr(pos_ + 1, e - pos_ - 1));
      pos_ = e + 1;
      return;
    }
    if (ident_char(c)) {
      std::size_t b = pos_;
      while (pos_ < s_.size() && ident_char(s_[pos_])) ++pos_;
      tok_.kind = Token::Kind::Ident;
      tok_.text = to_upper(s_.substr(b, pos_ - b));
      return;
    }
    static const char* two[] = {"==", "!=", "<=", ">=", "&&", "||", "<>"};
    for (const char* t : two) {
      if (s_.substr(pos_, 2) == t) {
        tok_.kind = Token::Kind::Sym;
        tok_.text = t;
        pos_ += 2;
        if (tok_.text == "<>") tok_.text = "!=";
        return;
      }
    }
    if (c == '<' || c == '>' || c == '(' || c == ')' || c == ',' || c == '!' || c == '-' || c == '=') {
      tok_.kind = Token::Kind::Sym;
      tok_.text = std::string(1, c);
      if (c == '=') tok_.text = "==";  // a single '=' is read as '=='
      ++pos_;
      return;
    }
    fail(fmt::format("unexpected character '{}'", c));
    pos_ = s_.size();
  }

  bool is_sym(const char* t) const { return tok_.kind == Token::Kind::Sym && tok_.text == t; }
  bool is_word(const char* t) const { return tok_.kind == Token::Kind::Ident && tok_.text == t; }
  void expect(const char* t) {
    if (!is_sym(t)) fail(fmt::format("expected '{}'", t));
    else advance();
  }

  std::unique_ptr<Node> make(Node::Op op) {
    auto n = std::make_unique<Node>();
    n->op = op;
    return n;
  }

  std::unique_ptr<Node> parse_or() {
    auto l = parse_and();
    while (ok_ && (is_word("OR") || is_sym("||"))) {
      advance();
      auto n = make(Node::Op::Or);
      n->kids.push_back(std::move(l));
      n->kids.push_back(parse_and());
      l = std::move(n);
    }
    return l;
  }
  std::unique_ptr<Node> parse_and() {
    auto l = parse_not();
    while (ok_ && (is_word("AND") || is_sym("&&"))) {
      advance();
      auto n = make(Node::Op::And);
      n->kids.push_back(std::move(l));
      n->kids.push_back(parse_not());
      l = std::move(n);
    }
    return l;
  }
  std::unique_ptr<Node> parse_not() {
    if (is_word("NOT") || is_sym("!")) {
      advance();
      auto n = make(Node::Op::Not);
      n->kids.push_back(parse_not());
      return n;
    }
    return parse_compare();
  }
  std::unique_ptr<Node> parse_compare() {
    auto l = parse_operand();
    if (!ok_) return l;
    static const char* ops[] = {"==", "!=", "<=", ">=", "<", ">"};
    for (const char* o : ops) {
      if (is_sym(o)) {
        advance();
        auto n = make(Node::Op::Cmp);
        n->text = o;
        n->kids.push_back(std::move(l));
        n->kids.push_back(parse_operand());
        return n;
      }
    }
    bool neg = false;
    if (is_word("NOT")) {
      // "x not in (...)": only valid when followed by IN.
      std::size_t save_pos = pos_;
      Token save = tok_;
      advance();
      if (!is_word("IN")) {
        pos_ = save_pos;
        tok_ = save;
        fail("expected 'in' after 'not'");
        return l;
      }
      neg = true;
    }
    if (is_word("IN")) {
      advance();
      expect("(");
      auto n = make(Node::Op::In);
      n->negate_in = neg;
      n->kids.push_back(std::move(l));
      if (!is_sym(")")) {
        n->kids.push_back(parse_operand());
        while (ok_ && is_sym(",")) {
          advance();
          n->kids.push_back(parse_operand());
        }
      }
      expect(")");
      return n;
    }
    return l;
  }
  std::unique_ptr<Node> parse_operand() {
    if (!ok_) return make(Node::Op::Number);
    if (tok_.kind == Token::Kind::Number) {
      auto n = make(Node::Op::Number);
      n->number = tok_.number;
      advance();
      return n;
    }
    if (tok_.kind == Token::Kind::Text) {
      auto n = make(Node::Op::Text);
      n->text = tok_.text;
      advance();
      return n;
    }
    if (is_sym("-")) {
      advance();
      auto n = make(Node::Op::Neg);
      n->kids.push_back(parse_operand());
      return n;
    }
    if (is_sym("(")) {
      advance();
      auto n = parse_or();
      expect(")");
      return n;
    }
    if (tok_.kind == Token::Kind::Ident) {
      std::string name = tok_.text;
      advance();
      if (name == "ABS" && is_sym("(")) {
        advance();
        auto n = make(Node::Op::Abs);
        n->kids.push_back(parse_or());
        expect(")");
        return n;
      }
      if (name == "OPTION" && is_sym("(")) {
        advance();
        if (tok_.kind != Token::Kind::Ident) {
          fail("expected an option name in OPTION()");
          return make(Node::Op::Number);
        }
        auto n = make(Node::Op::Option);
        n->text = tok_.text;
        p_.options_.push_back(n->text);
        advance();
        expect(")");
        return n;
      }
      if (name == "NEXT_LINE_STARTS_WITH" && is_sym("(")) {
        advance();
        if (tok_.kind != Token::Kind::Text) {
          fail("NEXT_LINE_STARTS_WITH() needs a quoted text");
          return make(Node::Op::Number);
        }
        auto n = make(Node::Op::LineStarts);
        n->text = tok_.text;
        advance();
        expect(")");
        return n;
      }
      if (name == "NEXT_LINE_LENGTH" && is_sym("(")) {
        advance();
        expect(")");
        return make(Node::Op::LineLength);
      }
      if (is_sym("(")) {
        fail(fmt::format("unknown function '{}'", name));
        return make(Node::Op::Number);
      }
      auto n = make(Node::Op::Field);
      n->text = name;
      p_.fields_.push_back(name);
      return n;
    }
    if (tok_.kind == Token::Kind::End) fail("unexpected end of condition");
    else fail(fmt::format("unexpected '{}'", tok_.text));
    return make(Node::Op::Number);
  }

  std::string_view s_;
  std::size_t pos_ = 0;
  Token tok_;
  bool ok_ = true;
  std::string err_;
  Predicate& p_;
};

namespace {

PredicateValue eval(const Node& n, const PredicateContext& ctx);

bool truthy(const PredicateValue& v) { return v.is_text ? !trim(v.text).empty() : v.number != 0.0; }

PredicateValue num(double d) {
  PredicateValue v;
  v.number = d;
  return v;
}

double as_number(const PredicateValue& v, bool& ok) {
  ok = true;
  if (!v.is_text) return v.number;
  double d = 0.0;
  std::string_view t = trim(v.text);
  if (t.empty()) return 0.0;
  if (parse_real(t, d) == NumStatus::Ok) return d;
  ok = false;
  return 0.0;
}

/// -1, 0, 1 for ordering; 2 if not comparable.
int compare(const PredicateValue& a, const PredicateValue& b) {
  if (a.is_text && b.is_text) {
    std::string x = to_upper(trim(a.text)), y = to_upper(trim(b.text));
    return x < y ? -1 : (x == y ? 0 : 1);
  }
  bool oka = false, okb = false;
  double x = as_number(a, oka), y = as_number(b, okb);
  if (!oka || !okb) return 2;
  return x < y ? -1 : (x == y ? 0 : 1);
}

PredicateValue eval(const Node& n, const PredicateContext& ctx) {
  switch (n.op) {
    case Node::Op::Number: return num(n.number);
    case Node::Op::Text: {
      PredicateValue v;
      v.is_text = true;
      v.text = n.text;
      return v;
    }
    case Node::Op::Field: {
      auto v = ctx.field(n.text);
      return v ? *v : num(0.0);
    }
    case Node::Op::Option: return num(ctx.option(n.text) ? 1.0 : 0.0);
    case Node::Op::LineStarts: {
      auto l = ctx.next_line();
      return num(l && l->substr(0, n.text.size()) == n.text ? 1.0 : 0.0);
    }
    case Node::Op::LineLength: {
      auto l = ctx.next_line();
      return num(l ? static_cast<double>(trim(*l).size()) : 0.0);
    }
    case Node::Op::Abs: {
      bool ok = false;
      double d = as_number(eval(*n.kids[0], ctx), ok);
      return num(std::fabs(d));
    }
    case Node::Op::Neg: {
      bool ok = false;
      double d = as_number(eval(*n.kids[0], ctx), ok);
      return num(-d);
    }
    case Node::Op::Not: return num(truthy(eval(*n.kids[0], ctx)) ? 0.0 : 1.0);
    case Node::Op::And:
      return num(truthy(eval(*n.kids[0], ctx)) && truthy(eval(*n.kids[1], ctx)) ? 1.0 : 0.0);
    case Node::Op::Or:
      return num(truthy(eval(*n.kids[0], ctx)) || truthy(eval(*n.kids[1], ctx)) ? 1.0 : 0.0);
    case Node::Op::Cmp: {
      int c = compare(eval(*n.kids[0], ctx), eval(*n.kids[1], ctx));
      const std::string& o = n.text;
      bool r = false;
      if (c == 2) r = (o == "!=");
      else if (o == "==") r = c == 0;
      else if (o == "!=") r = c != 0;
      else if (o == "<") r = c < 0;
      else if (o == "<=") r = c <= 0;
      else if (o == ">") r = c > 0;
      else if (o == ">=") r = c >= 0;
      return num(r ? 1.0 : 0.0);
    }
    case Node::Op::In: {
      PredicateValue l = eval(*n.kids[0], ctx);
      bool found = false;
      for (std::size_t k = 1; k < n.kids.size() && !found; ++k) found = compare(l, eval(*n.kids[k], ctx)) == 0;
      return num(found != n.negate_in ? 1.0 : 0.0);
    }
  }
  return num(0.0);
}

}  // namespace

Predicate::Predicate() = default;
Predicate::~Predicate() = default;
Predicate::Predicate(Predicate&&) noexcept = default;
Predicate& Predicate::operator=(Predicate&&) noexcept = default;

std::shared_ptr<const Predicate> Predicate::parse(std::string_view text, std::string& error) {
  std::shared_ptr<Predicate> p(new Predicate());
  p->text_ = std::string(text);
  PredicateParser parser(text, *p);
  p->root_ = parser.run(error);
  if (!p->root_) return nullptr;
  return p;
}

bool Predicate::evaluate(const PredicateContext& ctx) const { return root_ && truthy(eval(*root_, ctx)); }

}  // namespace pontoon::keyword
