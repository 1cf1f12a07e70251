// SPDX-License-Identifier: MIT
/// @file
/// @brief Helpers of the model tests.
#include "test_helpers.hpp"

#include "keyword/schema.hpp"
#include "model/builder.hpp"

namespace pontoon::test {

const char* const kTermination = "*CONTROL_TERMINATION\n1.0\n";

Built build(const std::string& text) {
  Built b;
  b.deck = keyword::read_deck_text(text, "deck.k", keyword::SchemaRegistry::builtin(), b.diag);
  b.m = model::build_model(b.deck, b.diag);
  return b;
}

std::string Built::messages() const {
  std::string s;
  for (const auto& d : diag.items()) s += d.to_string() + (d.severity == Severity::Error ? "  [error]\n" : "\n");
  return s;
}

bool Built::has(Severity sev, const std::string& text) const {
  for (const auto& d : diag.items())
    if (d.severity == sev && d.to_string().find(text) != std::string::npos) return true;
  return false;
}

const Diagnostic* Built::find(const std::string& text) const {
  for (const auto& d : diag.items())
    if (d.to_string().find(text) != std::string::npos) return &d;
  return nullptr;
}

std::size_t Built::count(const std::string& text) const {
  std::size_t n = 0;
  for (const auto& d : diag.items())
    if (d.to_string().find(text) != std::string::npos) ++n;
  return n;
}

}  // namespace pontoon::test
