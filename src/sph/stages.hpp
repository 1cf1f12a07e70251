// SPDX-License-Identifier: MIT
/// @file
/// @brief The SPH stages and their factory.
///
/// Three stages share one sph::System:
///  - "sph.neighbours" (PreStep): START activation, re-sort + neighbour rebuild when the Verlet
///    skin is used up (or a particle was deactivated), ghost refresh, f = 0;
///  - "sph.forces" (InternalForce): density rate (eq. 3.34), forces (3.35 + Monaghan viscosity),
///    energy rate (3.36); reports the time-step bound, energies, frame and history;
///  - "sph.coupling" (ContactForce, only with *DEFINE_SPH_TO_SPH_COUPLING): penalty forces;
///  - "sph.update" (Update): v += (f/m + g) dt, x += v dt, rho, e, h (eqs. 4.5-4.6), p and c from
///    the EOS, MAXV / BOXID / DEATH deactivation.
/// Contact stages (ContactForce phase) may add to ParticleSet::f between forces and update.
#pragma once
#include <memory>

#include "state/stage.hpp"
#include "sph/system.hpp"

namespace pontoon::sph {

class SphFactory final : public state::StageFactory {
 public:
  explicit SphFactory(Options opt = {}) : opt_(opt) {}
  std::string_view name() const override { return "sph"; }
  bool needed_by(const model::Model& m) const override;
  void claim(const model::Model& m, state::Claims& c) const override;
  std::vector<std::unique_ptr<state::Stage>> create(const model::Model& m, state::State& s) const override;
  /// The system behind the last create() (tests and benchmarks).
  std::shared_ptr<System> last_system() const { return last_; }

 private:
  Options opt_;
  mutable std::shared_ptr<System> last_;
};

}  // namespace pontoon::sph
