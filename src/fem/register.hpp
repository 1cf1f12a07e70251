// SPDX-License-Identifier: MIT
/// @file
/// @brief Registration of the finite-element stage factories (solids, loads, conditions).
#pragma once
#include "state/stage.hpp"

namespace pontoon::fem {

/// Adds, in this order: solid elements, body loads, SPC, prescribed nodal motion.
void register_stages(state::StageRegistry& reg);

}  // namespace pontoon::fem
