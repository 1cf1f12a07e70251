// SPDX-License-Identifier: MIT
/// @file
/// @brief Initial nodal state from the model: coordinates and *INITIAL_VELOCITY* cards.
#pragma once
#include <vector>

#include "core/types.hpp"
#include "state/node_state.hpp"

namespace pontoon::model { struct Model; }

namespace pontoon::engine {

/// Sizes every nodal array and sets x0 = x = model coordinates, v = a = f = 0, mass = 0.
void init_nodes(const model::Model& m, state::NodeState& n);

/// Applies, in this order, *INITIAL_VELOCITY, *INITIAL_VELOCITY_GENERATION and
/// *INITIAL_VELOCITY_NODE (a later card overrides an earlier one on the same node).
void apply_initial_velocities(const model::Model& m, state::NodeState& n);

/// Dense node indices of the elements (solids, shells, SPH) of one part, sorted, unique.
std::vector<Index> part_nodes(const model::Model& m, Index part);

}  // namespace pontoon::engine
