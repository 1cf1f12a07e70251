// SPDX-License-Identifier: MIT
/// @file
/// @brief Loading keyword layouts from XML (keywords/README.md) and resolving written names.
#include "keyword/schema.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <mutex>
#include <pugixml.hpp>
#include <set>
#include <sstream>

#include "keyword/lexer.hpp"
#include "keyword/predicate.hpp"

#ifndef PONTOON_KEYWORD_DIR
#define PONTOON_KEYWORD_DIR "keywords"
#endif

namespace pontoon::keyword {

const char* to_string(FieldType t) {
  switch (t) {
    case FieldType::Int: return "int";
    case FieldType::Real: return "real";
    case FieldType::String: return "string";
  }
  return "?";
}

const char* to_string(Support s) {
  switch (s) {
    case Support::Simulated: return "simulated";
    case Support::Parsed: return "parsed";
    case Support::Ignored: return "ignored";
  }
  return "?";
}

bool FieldSchema::value_ignored(double x) const {
  if (ignored) return x != default_number.value_or(0.0);
  if (simulated.empty()) return false;
  if (default_number && x == *default_number) return false;
  return std::find(simulated.begin(), simulated.end(), x) == simulated.end();
}

bool FieldSchema::text_ignored(const std::string& upper) const {
  if (ignored) return !upper.empty() && upper != to_upper(default_text.value_or(""));
  if (simulated_text.empty() || upper.empty()) return false;
  return std::find(simulated_text.begin(), simulated_text.end(), upper) == simulated_text.end();
}

std::string FieldSchema::support_note() const {
  if (ignored) return name;
  if (simulated.empty() && simulated_text.empty()) return {};
  std::string out = name + " other than";
  for (double x : simulated) out += fmt::format(" {}", x);
  for (const auto& t : simulated_text) out += " " + t;
  return out;
}

namespace {

/// Reads one XML file; every problem is reported as `file:line: message`.
class XmlLoader {
 public:
  XmlLoader(std::string file, Diagnostics& diag) : file_(std::move(file)), diag_(diag) {}

  std::vector<KeywordSchema> load() {
    std::vector<KeywordSchema> out;
    std::ifstream in(file_, std::ios::binary);
    if (!in) {
      diag_.error({file_, 0}, "", "", "cannot open keyword schema file");
      return out;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    text_ = ss.str();
    pugi::xml_document doc;
    pugi::xml_parse_result r = doc.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!r) {
      diag_.error({file_, line_of(r.offset)}, "", "", fmt::format("XML error: {}", r.description()));
      return out;
    }
    pugi::xml_node root = doc.document_element();
    std::string rn = root.name();
    if (rn == "keyword") {
      out.push_back(keyword(root));
    } else if (rn == "keywords") {
      for (pugi::xml_node k : root.children()) {
        if (k.type() != pugi::node_element) continue;
        if (std::string(k.name()) == "keyword") out.push_back(keyword(k));
        else error(k, fmt::format("unexpected element <{}> (expected <keyword>)", k.name()));
      }
    } else {
      error(root, fmt::format("root element must be <keyword>, not <{}>", rn));
    }
    return out;
  }

  bool failed() const { return failed_; }

 private:
  int line_of(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    auto end = text_.begin() + std::min<std::ptrdiff_t>(offset, static_cast<std::ptrdiff_t>(text_.size()));
    return 1 + static_cast<int>(std::count(text_.begin(), end, '\n'));
  }
  void error(const pugi::xml_node& n, std::string m) {
    failed_ = true;
    diag_.error({file_, line_of(n.offset_debug())}, kw_, "", std::move(m));
  }
  void warning(const pugi::xml_node& n, std::string m) {
    diag_.warning({file_, line_of(n.offset_debug())}, kw_, "", std::move(m));
  }
  void check_attributes(const pugi::xml_node& n, std::initializer_list<const char*> known) {
    for (pugi::xml_attribute a : n.attributes()) {
      bool ok = false;
      for (const char* k : known) ok = ok || std::string_view(a.name()) == k;
      if (!ok) warning(n, fmt::format("unknown attribute '{}' on <{}>", a.name(), n.name()));
    }
  }
  bool flag(const pugi::xml_node& n, const char* attr) {
    pugi::xml_attribute a = n.attribute(attr);
    if (!a) return false;
    std::string v = to_upper(trim(a.value()));
    if (v == "TRUE" || v == "1" || v == "YES") return true;
    if (v == "FALSE" || v == "0" || v == "NO") return false;
    error(n, fmt::format("attribute {}=\"{}\" must be true or false", attr, a.value()));
    return false;
  }
  int width(const pugi::xml_node& n, int dflt) {
    pugi::xml_attribute a = n.attribute("width");
    if (!a) return dflt;
    std::int64_t w = 0;
    if (parse_int(trim(a.value()), w) != NumStatus::Ok || w <= 0 || w > 1000) {
      error(n, fmt::format("bad width \"{}\"", a.value()));
      return dflt;
    }
    return static_cast<int>(w);
  }
  static std::string doc_of(const pugi::xml_node& n) {
    if (pugi::xml_attribute a = n.attribute("doc")) return a.value();
    if (pugi::xml_node d = n.child("doc")) return std::string(trim(d.text().get()));
    return {};
  }

  FieldSchema field(const pugi::xml_node& n) {
    FieldSchema f;
    check_attributes(n, {"name", "type", "width", "default", "required", "allowed", "support", "simulated", "doc"});
    f.name = to_upper(trim(n.attribute("name").value()));
    if (f.name.empty()) error(n, "<field> without a name");
    std::string t = to_upper(trim(n.attribute("type").value()));
    if (t == "INT" || t == "INTEGER" || t == "I") f.type = FieldType::Int;
    else if (t == "REAL" || t == "FLOAT" || t == "F" || t.empty()) f.type = FieldType::Real;
    else if (t == "STRING" || t == "TEXT" || t == "A") f.type = FieldType::String;
    else error(n, fmt::format("field {}: unknown type \"{}\" (int, real or string)", f.name, n.attribute("type").value()));
    f.width = width(n, 10);
    f.required = flag(n, "required");
    f.doc = doc_of(n);
    if (pugi::xml_attribute d = n.attribute("default")) {
      std::string_view v = trim(d.value());
      if (f.type == FieldType::String) {
        f.default_text = std::string(v);
      } else if (!v.empty()) {
        double x = 0.0;
        if (parse_real(v, x) != NumStatus::Ok) error(n, fmt::format("field {}: default \"{}\" is not a number", f.name, v));
        else if (f.type == FieldType::Int && x != static_cast<double>(static_cast<std::int64_t>(x)))
          error(n, fmt::format("field {}: default \"{}\" is not an integer", f.name, v));
        else f.default_number = x;
      }
    }
    value_list(n, f, "allowed", f.allowed, f.allowed_text);
    value_list(n, f, "simulated", f.simulated, f.simulated_text);
    if (pugi::xml_attribute a = n.attribute("support")) {
      const std::string sup = to_upper(trim(a.value()));
      if (sup == "IGNORED") f.ignored = true;
      else if (sup != "SIMULATED") error(n, fmt::format("field {}: support=\"{}\" must be simulated or ignored", f.name, a.value()));
      if (f.ignored && (!f.simulated.empty() || !f.simulated_text.empty()))
        error(n, fmt::format("field {}: support=\"ignored\" and simulated=\"...\" exclude each other", f.name));
    }
    return f;
  }

  /// A list attribute of values ("allowed", "simulated"), numbers or upper-case text by field type.
  void value_list(const pugi::xml_node& n, const FieldSchema& f, const char* attr, std::vector<double>& nums,
                  std::vector<std::string>& texts) {
    pugi::xml_attribute a = n.attribute(attr);
    if (!a) return;
    std::string s = a.value();
    std::replace(s.begin(), s.end(), ',', ' ');
    std::istringstream is(s);
    std::string tok;
    while (is >> tok) {
      if (f.type == FieldType::String) {
        texts.push_back(to_upper(tok));
      } else {
        double x = 0.0;
        if (parse_real(tok, x) != NumStatus::Ok) error(n, fmt::format("field {}: {} value \"{}\" is not a number", f.name, attr, tok));
        else nums.push_back(x);
      }
    }
  }

  CardSchema card(const pugi::xml_node& n, std::size_t index) {
    CardSchema c;
    check_attributes(n, {"name", "optional", "when", "fixed_width", "doc"});
    c.name = n.attribute("name") ? n.attribute("name").value() : std::to_string(index + 1);
    c.optional = flag(n, "optional");
    c.fixed_width = flag(n, "fixed_width");
    if (pugi::xml_attribute w = n.attribute("when")) {
      c.when_text = w.value();
      std::string err;
      c.when = Predicate::parse(c.when_text, err);
      if (!c.when) error(n, fmt::format("card {}: bad condition \"{}\": {}", c.name, c.when_text, err));
    }
    for (pugi::xml_node f : n.children()) {
      if (f.type() != pugi::node_element) continue;
      std::string en = f.name();
      if (en == "field") {
        c.fields.push_back(field(f));
      } else if (en == "unused") {
        check_attributes(f, {"width", "doc"});
        FieldSchema u;
        u.unused = true;
        u.type = FieldType::String;
        u.width = width(f, 10);
        c.fields.push_back(u);
      } else if (en == "doc") {
      } else {
        error(f, fmt::format("card {}: unexpected element <{}>", c.name, en));
      }
    }
    if (c.fields.empty()) error(n, fmt::format("card {} has no fields", c.name));
    std::set<std::string> seen;
    for (const auto& f : c.fields) {
      if (f.unused || f.name.empty()) continue;
      if (!seen.insert(f.name).second) error(n, fmt::format("card {}: field {} appears twice", c.name, f.name));
    }
    return c;
  }

  KeywordSchema keyword(const pugi::xml_node& n) {
    KeywordSchema k;
    check_attributes(n, {"name", "support", "id_pool", "doc", "family"});
    k.name = to_upper(trim(n.attribute("name").value()));
    kw_ = k.name;
    k.source_file = file_;
    if (k.name.size() < 2 || k.name[0] != '*') error(n, fmt::format("keyword name \"{}\" must start with '*'", k.name));
    std::size_t us = k.name.find('_');
    k.family = k.name.size() > 1 ? k.name.substr(1, us == std::string::npos ? std::string::npos : us - 1) : "";
    std::string sup = to_upper(trim(n.attribute("support").value()));
    if (sup.empty() || sup == "PARSED") k.support = Support::Parsed;
    else if (sup == "SIMULATED") k.support = Support::Simulated;
    else if (sup == "IGNORED") k.support = Support::Ignored;
    else error(n, fmt::format("unknown support \"{}\" (simulated, parsed or ignored)", sup));
    k.id_pool = n.attribute("id_pool").value();
    k.doc = doc_of(n);
    std::size_t ncard = 0;
    for (pugi::xml_node c : n.children()) {
      if (c.type() != pugi::node_element) continue;
      std::string en = c.name();
      if (en == "doc") continue;
      if (en == "alias") {
        check_attributes(c, {"name"});
        std::string a = to_upper(trim(c.attribute("name").value()));
        if (a.size() < 2 || a[0] != '*') error(c, fmt::format("alias \"{}\" must start with '*'", a));
        else k.aliases.push_back(a);
      } else if (en == "option") {
        check_attributes(c, {"name", "order", "support", "doc"});
        OptionSchema o;
        o.name = to_upper(trim(c.attribute("name").value()));
        if (pugi::xml_attribute a = c.attribute("support")) {
          const std::string osup = to_upper(trim(a.value()));
          if (osup == "IGNORED") o.ignored = true;
          else if (osup != "SIMULATED") error(c, fmt::format("option {}: support=\"{}\" must be simulated or ignored", o.name, a.value()));
        }
        if (!o.name.empty() && o.name[0] == '_') o.name.erase(0, 1);
        if (o.name.empty()) error(c, "<option> without a name");
        o.order = c.attribute("order").as_int(0);
        std::size_t oc = 0;
        for (pugi::xml_node cc : c.children()) {
          if (cc.type() != pugi::node_element) continue;
          if (std::string(cc.name()) == "card") o.cards.push_back(card(cc, oc++));
          else if (std::string(cc.name()) != "doc") error(cc, fmt::format("option {}: unexpected element <{}>", o.name, cc.name()));
        }
        k.options.push_back(std::move(o));
      } else if (en == "card") {
        CardGroup g;
        g.cards.push_back(card(c, ncard++));
        g.name = g.cards.back().name;
        k.groups.push_back(std::move(g));
      } else if (en == "repeat" || en == "table") {
        check_attributes(c, {"name", "doc"});
        CardGroup g;
        g.repeat = true;
        g.name = c.attribute("name").value();
        for (pugi::xml_node cc : c.children()) {
          if (cc.type() != pugi::node_element) continue;
          if (std::string(cc.name()) == "card") g.cards.push_back(card(cc, ncard++));
          else if (std::string(cc.name()) != "doc") error(cc, fmt::format("repeat {}: unexpected element <{}>", g.name, cc.name()));
        }
        if (g.cards.empty()) error(c, "<repeat> without cards");
        k.groups.push_back(std::move(g));
      } else {
        error(c, fmt::format("unexpected element <{}>", en));
      }
    }
    validate(n, k);
    kw_.clear();
    return k;
  }

  /// Conditions may only name fields and options of the same keyword.
  void validate(const pugi::xml_node& n, const KeywordSchema& k) {
    std::set<std::string> fields, options;
    for (const auto& o : k.options) {
      options.insert(o.name);
      for (const auto& c : o.cards)
        for (const auto& f : c.fields) fields.insert(f.name);
    }
    for (const auto& g : k.groups)
      for (const auto& c : g.cards)
        for (const auto& f : c.fields) fields.insert(f.name);
    auto check = [&](const CardSchema& c) {
      if (!c.when) return;
      for (const auto& f : c.when->fields())
        if (!fields.count(f)) error(n, fmt::format("card {}: condition names unknown field {}", c.name, f));
      for (const auto& o : c.when->options())
        if (!options.count(o)) error(n, fmt::format("card {}: condition names unknown option {}", c.name, o));
    };
    for (const auto& o : k.options)
      for (const auto& c : o.cards) check(c);
    for (const auto& g : k.groups)
      for (const auto& c : g.cards) check(c);
  }

  std::string file_;
  Diagnostics& diag_;
  std::string text_;
  std::string kw_;
  bool failed_ = false;
};

}  // namespace

SchemaRegistry SchemaRegistry::load(const std::string& dir, Diagnostics& diag) {
  namespace fs = std::filesystem;
  SchemaRegistry reg;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    diag.error({dir, 0}, "", "", "keyword schema directory not found");
    return reg;
  }
  std::vector<std::string> files;
  for (fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
       !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec) && it->path().extension() == ".xml") files.push_back(it->path().string());
  }
  if (ec) diag.error({dir, 0}, "", "", fmt::format("cannot list keyword schema directory: {}", ec.message()));
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    XmlLoader loader(f, diag);
    auto kws = loader.load();
    for (auto& k : kws) {
      for (const std::string* nm : [&] {
             std::vector<const std::string*> v{&k.name};
             for (const auto& a : k.aliases) v.push_back(&a);
             return v;
           }()) {
        if (const KeywordSchema* prev = reg.find(*nm))
          diag.error({f, 0}, k.name, "", fmt::format("keyword name {} is already defined in {}", *nm, prev->source_file));
      }
      reg.add(std::move(k));
    }
  }
  return reg;
}

std::string SchemaRegistry::default_dir() {
  if (const char* e = std::getenv("PONTOON_KEYWORDS"); e && *e) return e;
  return PONTOON_KEYWORD_DIR;
}

const SchemaRegistry& SchemaRegistry::builtin() {
  static std::once_flag once;
  static SchemaRegistry reg;
  static std::string failure;
  std::call_once(once, [] {
    Diagnostics d;
    reg = load(default_dir(), d);
    if (d.has_errors()) {
      std::string msg = fmt::format("cannot load the keyword schemas from {}:", default_dir());
      std::size_t shown = 0;
      for (const auto& x : d.items()) {
        if (x.severity != Severity::Error) continue;
        if (++shown > 10) {
          msg += fmt::format("\n  ... and {} more errors", d.error_count() - 10);
          break;
        }
        msg += "\n  " + x.to_string();
      }
      failure = msg;
    }
  });
  if (!failure.empty()) throw Error(failure);
  return reg;
}

void SchemaRegistry::add(KeywordSchema k) {
  auto p = std::make_unique<KeywordSchema>(std::move(k));
  const KeywordSchema* raw = p.get();
  by_name_[raw->name] = raw;
  for (const auto& a : raw->aliases) by_name_[a] = raw;
  keywords_.push_back(std::move(p));
}

const KeywordSchema* SchemaRegistry::find(const std::string& name) const {
  auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : it->second;
}

namespace {

bool has_option(const KeywordSchema& k, std::string_view name) {
  for (const auto& o : k.options)
    if (o.name == name) return true;
  return false;
}

/// Split `rest` (without a leading '_') into known option names; options may contain '_'.
bool match_options(const KeywordSchema& k, std::string_view rest, std::vector<std::string>& out, int depth = 0) {
  if (rest.empty()) return true;
  if (depth > 32) return false;
  const bool title_is_id = has_option(k, "ID") && !has_option(k, "TITLE");
  auto try_one = [&](std::string_view written, const std::string& canonical) {
    if (written.empty() || rest.size() < written.size() || rest.compare(0, written.size(), written) != 0) return false;
    if (rest.size() > written.size() && rest[written.size()] != '_') return false;
    out.push_back(canonical);
    std::string_view tail = rest.size() > written.size() ? rest.substr(written.size() + 1) : std::string_view{};
    if (rest.size() > written.size() && tail.empty()) {
      out.pop_back();
      return false;
    }
    if (match_options(k, tail, out, depth + 1)) return true;
    out.pop_back();
    return false;
  };
  for (const auto& o : k.options)
    if (try_one(o.name, o.name)) return true;
  if (title_is_id && try_one("TITLE", "ID")) return true;
  return false;
}

}  // namespace

const KeywordSchema* SchemaRegistry::resolve(const std::string& written, std::vector<std::string>& options) const {
  options.clear();
  std::string_view w = written;
  std::size_t end = w.size();
  while (true) {
    std::string prefix(w.substr(0, end));
    if (const KeywordSchema* k = find(prefix)) {
      std::vector<std::string> opts;
      std::string_view rest = end < w.size() ? w.substr(end + 1) : std::string_view{};
      if ((end == w.size() || !rest.empty()) && match_options(*k, rest, opts)) {
        options = std::move(opts);
        return k;
      }
    }
    if (end == 0) break;
    std::size_t us = w.rfind('_', end - 1);
    if (us == std::string_view::npos || us == 0) break;
    end = us;
  }
  // A trailing numeric suffix is part of some keyword names (*CASE_BEGIN_3,
  // *AIRBAG_SIMPLE_PRESSURE_VOLUME_1): retry without it.
  const std::size_t us = written.rfind('_');
  if (us != std::string::npos && us + 1 < written.size() &&
      written.find_first_not_of("0123456789", us + 1) == std::string::npos)
    return resolve(written.substr(0, us), options);
  return nullptr;
}

}  // namespace pontoon::keyword
