// SPDX-License-Identifier: MIT
/// @file
/// @brief The explicit list of physics modules whose stage factories the engine may schedule.
#pragma once
#include "state/stage.hpp"

namespace pontoon::app {

/// Adds every available module's factories in a fixed order (solids and conditions, rigid
/// bodies, SPH when built, contact later). The engine keeps only those a deck needs.
void register_all(state::StageRegistry& reg);

}  // namespace pontoon::app
