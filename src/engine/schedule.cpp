// SPDX-License-Identifier: MIT
/// @file
/// @brief Stage selection ("run only what the deck needs") and ordering.
#include "engine/schedule.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace pontoon::engine {

std::string_view phase_name(state::Phase p) {
  switch (p) {
    case state::Phase::PreStep: return "PreStep";
    case state::Phase::InternalForce: return "InternalForce";
    case state::Phase::ContactForce: return "ContactForce";
    case state::Phase::ExternalForce: return "ExternalForce";
    case state::Phase::RigidBody: return "RigidBody";
    case state::Phase::Constraint: return "Constraint";
    case state::Phase::Update: return "Update";
    case state::Phase::PostStep: return "PostStep";
  }
  return "?";
}

Schedule Schedule::build(const model::Model& m, const state::StageRegistry& registry,
                         state::State& s) {
  Schedule sch;
  for (const auto& f : registry.factories()) {
    if (!f->needed_by(m)) continue;
    sch.factories_.emplace_back(f->name());
    for (auto& st : f->create(m, s)) sch.stages_.push_back(std::move(st));
  }
  for (const auto& st : sch.stages_) sch.by_phase_[static_cast<int>(st->phase())].push_back(st.get());
  for (auto& list : sch.by_phase_)
    std::stable_sort(list.begin(), list.end(),
                     [](const state::Stage* a, const state::Stage* b) { return a->order() < b->order(); });
  return sch;
}

std::string Schedule::describe() const {
  std::string out = "active stages:\n";
  if (stages_.empty()) out += "  (none)\n";
  for (int p = 0; p < kPhaseCount; ++p)
    for (const state::Stage* st : by_phase_[p])
      out += fmt::format("  {:<14} {}\n", phase_name(static_cast<state::Phase>(p)), st->name());
  return out;
}

}  // namespace pontoon::engine
