// SPDX-License-Identifier: MIT
/// @file
/// @brief Registration of the contact stage factory (SPH particles against structure segments).
#pragma once
#include "state/stage.hpp"

namespace pontoon::contact {

/// Adds the factory of *CONTACT_AUTOMATIC_NODES_TO_SURFACE with SPH particles on the tracked
/// side (see docs/contact.md).
void register_stages(state::StageRegistry& reg);

}  // namespace pontoon::contact
