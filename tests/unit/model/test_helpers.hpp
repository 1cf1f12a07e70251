// SPDX-License-Identifier: MIT
/// @file
/// @brief Helpers of the model tests: build a model from deck text held in a string.
#pragma once
#include <string>

#include "core/diagnostics.hpp"
#include "keyword/deck.hpp"
#include "model/model.hpp"

namespace pontoon::test {

struct Built {
  keyword::Deck deck;
  Diagnostics diag;
  model::Model m;
  /// Every diagnostic, one per line (for failure messages).
  std::string messages() const;
  /// True when some diagnostic of `sev` contains every given piece of text.
  bool has(Severity sev, const std::string& text) const;
  /// The first diagnostic containing `text` (nullptr if none).
  const Diagnostic* find(const std::string& text) const;
  std::size_t count(const std::string& text) const;
};

/// Read `text` as "deck.k" and build it.
Built build(const std::string& text);

/// A minimal valid trailer: *CONTROL_TERMINATION with ENDTIM 1.0.
extern const char* const kTermination;

}  // namespace pontoon::test
