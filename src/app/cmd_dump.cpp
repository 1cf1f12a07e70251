// SPDX-License-Identifier: MIT
/// @file
/// @brief `pontoon dump DECK`: every keyword block as JSON, one object per card (one per row of a
/// table), LS-DYNA field names, defaults applied, blank without default = null.
#include <fmt/format.h>

#include <cstdio>
#include <string>

#include "app/commands.hpp"
#include "app/common.hpp"

namespace pontoon::app {
namespace {

void value_json(std::string& out, const keyword::Deck& deck, const keyword::Value& v) {
  using K = keyword::Value::Kind;
  switch (v.kind) {
    case K::Blank: out += "null"; break;
    case K::Int: out += std::to_string(v.i); break;
    case K::Real: json_real(out, v.r); break;
    case K::String: json_string(out, deck.string(v.s)); break;
  }
}

void record_json(std::string& out, const keyword::Deck& deck, const keyword::Record& rec) {
  out += "{\"keyword\": ";
  json_string(out, rec.keyword());
  out += ", \"written_as\": ";
  json_string(out, rec.written_as);
  out += ", \"file\": ";
  json_string(out, deck.file(rec.file));
  out += fmt::format(", \"line\": {}", rec.line);
  if (!rec.schema) out += ", \"unknown\": true";
  if (!rec.options.empty()) {
    out += ", \"options\": [";
    for (std::size_t k = 0; k < rec.options.size(); ++k) {
      if (k) out += ", ";
      json_string(out, rec.options[k]);
    }
    out += "]";
  }
  out += ", \"cards\": [";
  for (std::size_t c = 0; c < rec.cards.size(); ++c) {
    const keyword::Card& card = rec.cards[c];
    if (c) out += ", ";
    out += "{";
    bool first = true;
    if (card.schema) {
      for (std::size_t f = 0; f < card.schema->fields.size(); ++f) {
        const auto& fs = card.schema->fields[f];
        if (fs.unused) continue;
        if (!first) out += ", ";
        first = false;
        json_string(out, fs.name);
        out += ": ";
        const std::size_t vi = card.first + f;
        if (vi < rec.values.size()) value_json(out, deck, rec.values[vi]);
        else out += "null";
      }
    }
    out += "}";
  }
  out += "]";
  if (!rec.raw_lines.empty() && (!rec.schema || rec.cards.empty())) {
    out += ", \"raw\": [";
    for (std::size_t k = 0; k < rec.raw_lines.size(); ++k) {
      if (k) out += ", ";
      json_string(out, rec.raw_lines[k]);
    }
    out += "]";
  }
  out += "}";
}

}  // namespace

int cmd_dump(int argc, char** argv) {
  for (int k = 1; k < argc; ++k)
    if (argv[k][0] == '-') {
      std::fprintf(stderr, "dump: unknown option %s\nusage: pontoon dump DECK\n", argv[k]);
      return 2;
    }
  std::string path;
  if (!one_deck(argc, argv, "pontoon dump DECK", path)) return 2;
  Diagnostics diag;
  keyword::Deck deck = load_deck(path, diag);
  std::string out;
  out.reserve(1 << 20);
  out += "{\"title\": ";
  json_string(out, deck.title);
  out += ",\n \"records\": [";
  for (std::size_t r = 0; r < deck.records.size(); ++r) {
    out += r ? ",\n  " : "\n  ";
    record_json(out, deck, deck.records[r]);
    if (out.size() > (1u << 20)) {
      std::fwrite(out.data(), 1, out.size(), stdout);
      out.clear();
    }
  }
  out += "\n ]}\n";
  std::fwrite(out.data(), 1, out.size(), stdout);
  print_diagnostics(diag, stderr);
  return diag.has_errors() ? 2 : 0;
}

}  // namespace pontoon::app
