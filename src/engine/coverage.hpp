// SPDX-License-Identifier: MIT
/// @file
/// @brief What the engine will not simulate: parts and contacts that no stage factory claims.
#pragma once
#include "core/diagnostics.hpp"
#include "state/stage.hpp"

namespace pontoon::model { struct Model; }

namespace pontoon::engine {

/// Adds to `diag`, as inputs the engine does not act on (Diagnostic::ignored), every part that
/// has elements and every contact definition that no factory of `registry` claims (for example a
/// deformable shell part, or a tied contact). `pontoon check` lists them; `pontoon run` refuses
/// the deck unless `--allow-ignored` is given.
void report_unsimulated(const model::Model& m, const state::StageRegistry& registry, Diagnostics& diag);

}  // namespace pontoon::engine
