// SPDX-License-Identifier: MIT
/// @file
/// @brief The registry loaded once from the repository's keywords/ directory.
#pragma once
#include "keyword/schema.hpp"

namespace pontoon::keyword::kwtest {

inline Diagnostics& shipped_diagnostics() {
  static Diagnostics d;
  return d;
}

inline const SchemaRegistry& shipped() {
  static SchemaRegistry reg = SchemaRegistry::load(PONTOON_KEYWORD_DIR, shipped_diagnostics());
  return reg;
}

}  // namespace pontoon::keyword::kwtest
