// SPDX-License-Identifier: MIT
/// @file
/// @brief *EOS_LINEAR_POLYNOMIAL pressure, derivatives, sound speed and energy update.
///
///   p = C0 + C1 mu + C2 mu^2 + C3 mu^3 + (C4 + C5 mu + C6 mu^2) E,   mu = rho/rho0 - 1,
/// E = internal energy per unit reference volume. LS-DYNA convention: in expanded elements
/// (mu < 0) the C2 mu^2 and C6 mu^2 terms are set to zero.
#pragma once
#include <cmath>

#include "core/types.hpp"
#include "kernels/eos/energy_update.hpp"
#include "kernels/eos/params.hpp"

namespace pontoon::kernels::eos {

/// p = a + b E at compression mu.
inline PressureSplit split(const LinearPolynomialParams& q, Real mu) {
  const Real m2 = mu >= 0 ? mu * mu : 0.0;  // mu^2 terms act only in compression
  return {q.c0 + q.c1 * mu + q.c2 * m2 + q.c3 * mu * mu * mu, q.c4 + q.c5 * mu + q.c6 * m2};
}

/// Pressure (compression positive).
inline Real pressure(const LinearPolynomialParams& q, Real mu, Real e) {
  const PressureSplit s = split(q, mu);
  return s.a + s.b * e;
}
/// Same, with the reference density argument used by the Gruneisen overload (ignored here).
inline Real pressure(const LinearPolynomialParams& q, Real /*rho0*/, Real mu, Real e) {
  return pressure(q, mu, e);
}

/// da/dmu and db/dmu (one-sided at mu = 0: the compression branch is used for mu >= 0).
inline PressureSplit split_derivative(const LinearPolynomialParams& q, Real mu) {
  const Real two_m = mu >= 0 ? 2.0 * mu : 0.0;
  return {q.c1 + q.c2 * two_m + 3.0 * q.c3 * mu * mu, q.c5 + q.c6 * two_m};
}

/// dp/dmu at fixed E.
inline Real dp_dmu(const LinearPolynomialParams& q, Real mu, Real e) {
  const PressureSplit d = split_derivative(q, mu);
  return d.a + d.b * e;
}

/// dp/dmu at fixed E, uniform signature with the Gruneisen overload (rho0 unused).
inline Real dp_dmu(const LinearPolynomialParams& q, Real /*rho0*/, Real mu, Real e) {
  return dp_dmu(q, mu, e);
}

/// dp/dE at fixed mu.
inline Real dp_de(const LinearPolynomialParams& q, Real mu) { return split(q, mu).b; }

/// Isentropic sound speed squared (may be <= 0 in strong tension; callers floor it).
inline Real sound_speed_sq(const LinearPolynomialParams& q, Real rho0, Real mu, Real e) {
  const PressureSplit s = split(q, mu);
  const PressureSplit d = split_derivative(q, mu);
  return sound_speed_sq_from_split(rho0, mu, e, s.a + s.b * e, s.b, d.a, d.b);
}

/// Sound speed sqrt(max(c^2, 0)).
inline Real sound_speed(const LinearPolynomialParams& q, Real rho0, Real mu, Real e) {
  const Real c2 = sound_speed_sq(q, rho0, mu, e);
  return c2 > 0 ? std::sqrt(c2) : 0.0;
}

/// Trapezoidal energy update to compression mu_np1 (see energy_update.hpp). rho0 is unused
/// (kept so that both EOS kernels share one signature).
inline EnergyUpdate update_energy(const LinearPolynomialParams& q, Real /*rho0*/, Real mu_np1,
                                  Real e_n, Real p_n, Real dv, Real q_n = 0, Real q_np1 = 0,
                                  Real de_other = 0, Real p_min = -kInfinity) {
  return update_energy(split(q, mu_np1), e_n, p_n, dv, q_n, q_np1, de_other, p_min);
}

/// Batch pressure over n lanes (rho0 unused, uniform signature).
inline void pressure_batch(const LinearPolynomialParams& q, Real /*rho0*/, Index n, const Real* mu,
                           const Real* e, Real* p) {
  for (Index i = 0; i < n; ++i) p[i] = pressure(q, mu[i], e[i]);
}

}  // namespace pontoon::kernels::eos
