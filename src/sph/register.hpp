// SPDX-License-Identifier: MIT
/// @file
/// @brief Registration of the SPH stage factory (*ELEMENT_SPH particles).
#pragma once
#include "state/stage.hpp"

namespace pontoon::sph {

/// Adds the SPH factory: it creates State::particles and the SPH stages only when the model has
/// SPH particles (sph.neighbours / sph.forces / sph.update, see docs/sph.md).
void register_stages(state::StageRegistry& reg);

}  // namespace pontoon::sph
