// SPDX-License-Identifier: MIT
/// @file
/// @brief Deck -> Model: binds every keyword block, resolves cross references, validates.
#pragma once
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "keyword/deck.hpp"
#include "model/model.hpp"

namespace pontoon::model {

/// Build the typed model of a read deck. Never throws for bad input: every problem (duplicate IDs,
/// undefined references, missing required cards, missing *CONTROL_TERMINATION, ...) goes into
/// `diag` with file, line, keyword and field, and building continues so that all are reported.
/// Keywords that are read but not simulated get one warning each. The model is usable only when
/// `diag.has_errors()` is false.
Model build_model(const keyword::Deck& deck, Diagnostics& diag);

/// Canonical keyword names that have a binder (the keywords the model gives a meaning to).
std::vector<std::string> bound_keywords();
/// Keywords the reader acts on itself (structure, parameters, includes and their
/// transformations): they have no binder and are never "not simulated".
bool structural(const std::string& kw);

/// Human-readable names for summaries ("*SECTION_SPH", "*MAT_NULL", "*EOS_GRUNEISEN").
const char* section_keyword(const Section& s);
const char* material_keyword(MaterialKind k);
const char* eos_keyword(EosKind k);

}  // namespace pontoon::model
