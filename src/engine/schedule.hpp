// SPDX-License-Identifier: MIT
/// @file
/// @brief Builds the ordered list of active stages from the registered factories and a model.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "state/stage.hpp"
#include "state/state.hpp"

namespace pontoon::engine {

/// Human-readable name of a phase ("InternalForce", ...).
std::string_view phase_name(state::Phase p);

/// The active stages in execution order: by phase, then Stage::order(), then factory order.
class Schedule {
 public:
  static constexpr int kPhaseCount = static_cast<int>(state::Phase::PostStep) + 1;

  /// Asks every factory whether `m` needs it and creates only those stages (in registry order).
  static Schedule build(const model::Model& m, const state::StageRegistry& registry, state::State& s);

  const std::vector<std::unique_ptr<state::Stage>>& stages() const { return stages_; }
  /// Stages of one phase, in order (raw pointers into stages()).
  const std::vector<state::Stage*>& phase(state::Phase p) const {
    return by_phase_[static_cast<int>(p)];
  }
  /// Names of the factories that were needed (in registry order).
  const std::vector<std::string>& active_factories() const { return factories_; }
  /// Multi-line plan: "active stages:" then one "  Phase  name" line per stage.
  std::string describe() const;
  bool empty() const { return stages_.empty(); }

 private:
  std::vector<std::unique_ptr<state::Stage>> stages_;
  std::array<std::vector<state::Stage*>, kPhaseCount> by_phase_;
  std::vector<std::string> factories_;
};

}  // namespace pontoon::engine
