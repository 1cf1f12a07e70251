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
///    the EOS, MAXV / BOXID / DEATH deactivation; tracks the largest Mach number per part and
///    reports it at the end of the run (mach_summary).
/// Contact stages (ContactForce phase) may add to ParticleSet::f between forces and update.
#pragma once
#include <memory>

#include "state/stage.hpp"
#include "sph/system.hpp"

namespace pontoon::sph {

/// Above this Mach number |v| / c0 the density varies by more than about 1 % (M^2 / 2 ... M^2).
inline constexpr Real kMachWarning = 0.1;

/// The end-of-run lines of the update stage: per SPH part with an EOS, the largest Mach number
/// (System::mach_records), and a warning line where it exceeds kMachWarning.
std::vector<state::Stage::SummaryLine> mach_summary(const model::Model& m, const System& sys);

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
