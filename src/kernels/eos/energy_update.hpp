// SPDX-License-Identifier: MIT
/// @file
/// @brief Implicit-in-energy trapezoidal internal-energy update shared by the EOS kernels.
///
/// Every EOS here is linear in the internal energy at fixed compression:
///   p(mu, E) = a(mu) + b(mu) * E,
/// with E the internal energy per unit reference volume. Over a step in which the relative
/// volume V = vol/vol0 changes by dV, the energy is integrated with the trapezoidal rule
///   E_{n+1} = E_n - 0.5 (p_n + q_n + p_{n+1} + q_{n+1}) dV + dE_other,
/// and, because p_{n+1} = a_{n+1} + b_{n+1} E_{n+1}, the update is solved in closed form:
///   E_{n+1} = (E_n - 0.5 (p_n + q_n + q_{n+1} + a_{n+1}) dV + dE_other) / (1 + 0.5 b_{n+1} dV).
/// q is the bulk (artificial) viscosity pressure; dE_other is any other work per reference
/// volume added in the step (deviatoric / viscous work). A pressure floor p_min (the MAT_NULL
/// cutoff) is honoured: if a + b E_{n+1} < p_min the step is redone with p_{n+1} = p_min.
#pragma once
#include "core/types.hpp"

namespace pontoon::kernels::eos {

/// Pressure split at fixed compression: p = a + b * E.
struct PressureSplit {
  Real a = 0;  ///< cold (energy-independent) part
  Real b = 0;  ///< dp/dE at fixed mu
};

/// Result of an energy update.
struct EnergyUpdate {
  Real e = 0;        ///< E_{n+1}: internal energy per unit reference volume
  Real p = 0;        ///< p_{n+1}: EOS pressure at the new state (after the p_min floor)
  bool cut = false;  ///< true when the pressure floor p_min was active
};

/// Closed-form trapezoidal energy update (see the file comment).
/// @param split_np1 a, b at the new compression mu_{n+1}
/// @param e_n       E_n (per unit reference volume)
/// @param p_n       pressure used at the start of the step (after any cutoff)
/// @param dv        V_{n+1} - V_n, change of relative volume (vol / reference vol)
/// @param q_n,q_np1 bulk-viscosity pressures at n and n+1 (0 when not used)
/// @param de_other  other work per reference volume added during the step
/// @param p_min     pressure floor (-inf = none)
inline EnergyUpdate update_energy(const PressureSplit& split_np1, Real e_n, Real p_n, Real dv,
                                  Real q_n = 0, Real q_np1 = 0, Real de_other = 0,
                                  Real p_min = -kInfinity) {
  EnergyUpdate r;
  const Real rhs = e_n - 0.5 * (p_n + q_n + q_np1 + split_np1.a) * dv + de_other;
  r.e = rhs / (1.0 + 0.5 * split_np1.b * dv);
  r.p = split_np1.a + split_np1.b * r.e;
  if (r.p < p_min) {
    r.cut = true;
    r.p = p_min;
    r.e = e_n - 0.5 * (p_n + q_n + p_min + q_np1) * dv + de_other;
  }
  return r;
}

/// Compression mu = rho/rho0 - 1 from density.
inline Real mu_from_density(Real rho, Real rho0) { return rho / rho0 - 1.0; }

/// Compression mu = 1/V - 1 from relative volume V = vol/vol0 = rho0/rho.
inline Real mu_from_relative_volume(Real v) { return 1.0 / v - 1.0; }

/// Isentropic sound speed squared from the split derivatives:
///   c^2 = dp/drho|_s + p/rho^2 dp/ds|_rho = (a' + b' E + p b / (1+mu)^2) / rho0,
/// with s the specific energy (E = rho0 s, E per unit reference volume), a' = da/dmu,
/// b' = db/dmu.
inline Real sound_speed_sq_from_split(Real rho0, Real mu, Real e, Real p, Real b, Real da_dmu,
                                      Real db_dmu) {
  const Real j = 1.0 + mu;
  return (da_dmu + db_dmu * e + p * b / (j * j)) / rho0;
}

}  // namespace pontoon::kernels::eos
