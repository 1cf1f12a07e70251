// SPDX-License-Identifier: MIT
/// @file
/// @brief *EOS_GRUNEISEN (Mie-Gruneisen, cubic us-up fit): pressure, derivatives, sound speed,
///        energy update (thesis eqs. 4.3-4.4).
///
/// mu = rho/rho0 - 1, E = internal energy per unit reference volume.
///   compression (mu > 0):
///     p = rho0 C^2 mu [1 + (1 - gamma0/2) mu - (a/2) mu^2]
///         / [1 - (S1 - 1) mu - S2 mu^2/(mu+1) - S3 mu^3/(mu+1)^2]^2  + (gamma0 + a mu) E
///   expansion (mu <= 0):
///     p = rho0 C^2 mu + (gamma0 + a mu) E
/// The denominator is squared (LS-DYNA form). It vanishes at finite compression for large S1..S3
/// (e.g. S1 = 2.56 near mu = 0.64); callers must keep mu below that limit.
#pragma once
#include <cmath>

#include "core/types.hpp"
#include "kernels/eos/energy_update.hpp"
#include "kernels/eos/params.hpp"

namespace pontoon::kernels::eos {

namespace detail {
/// Compression-branch numerator bracket N(mu), denominator bracket D(mu) and their derivatives.
struct GruneisenTerms {
  Real n, dn, d, dd;
};
inline GruneisenTerms gruneisen_terms(const GruneisenParams& g, Real mu) {
  const Real j = mu + 1.0;
  GruneisenTerms t;
  t.n = 1.0 + (1.0 - 0.5 * g.gamma0) * mu - 0.5 * g.a * mu * mu;
  t.dn = (1.0 - 0.5 * g.gamma0) - g.a * mu;
  t.d = 1.0 - (g.s1 - 1.0) * mu - g.s2 * mu * mu / j - g.s3 * mu * mu * mu / (j * j);
  t.dd = -(g.s1 - 1.0) - g.s2 * mu * (mu + 2.0) / (j * j) - g.s3 * mu * mu * (mu + 3.0) / (j * j * j);
  return t;
}
}  // namespace detail

/// p = a + b E at compression mu.
inline PressureSplit split(const GruneisenParams& g, Real rho0, Real mu) {
  const Real k = rho0 * g.c * g.c;
  const Real b = g.gamma0 + g.a * mu;
  if (mu > 0) {
    const detail::GruneisenTerms t = detail::gruneisen_terms(g, mu);
    return {k * mu * t.n / (t.d * t.d), b};
  }
  return {k * mu, b};
}

/// Pressure (compression positive).
inline Real pressure(const GruneisenParams& g, Real rho0, Real mu, Real e) {
  const PressureSplit s = split(g, rho0, mu);
  return s.a + s.b * e;
}

/// da/dmu and db/dmu (the expansion branch is used at mu = 0; both branches give rho0 C^2 there).
inline PressureSplit split_derivative(const GruneisenParams& g, Real rho0, Real mu) {
  const Real k = rho0 * g.c * g.c;
  if (mu > 0) {
    const detail::GruneisenTerms t = detail::gruneisen_terms(g, mu);
    const Real da = k * ((t.n + mu * t.dn) * t.d - 2.0 * mu * t.n * t.dd) / (t.d * t.d * t.d);
    return {da, g.a};
  }
  return {k, g.a};
}

/// dp/dmu at fixed E.
inline Real dp_dmu(const GruneisenParams& g, Real rho0, Real mu, Real e) {
  const PressureSplit d = split_derivative(g, rho0, mu);
  return d.a + d.b * e;
}

/// dp/dE at fixed mu.
inline Real dp_de(const GruneisenParams& g, Real mu) { return g.gamma0 + g.a * mu; }

/// Isentropic sound speed squared (may be <= 0 in strong tension; callers floor it).
inline Real sound_speed_sq(const GruneisenParams& g, Real rho0, Real mu, Real e) {
  const PressureSplit s = split(g, rho0, mu);
  const PressureSplit d = split_derivative(g, rho0, mu);
  return sound_speed_sq_from_split(rho0, mu, e, s.a + s.b * e, s.b, d.a, d.b);
}

/// Sound speed sqrt(max(c^2, 0)).
inline Real sound_speed(const GruneisenParams& g, Real rho0, Real mu, Real e) {
  const Real c2 = sound_speed_sq(g, rho0, mu, e);
  return c2 > 0 ? std::sqrt(c2) : 0.0;
}

/// Trapezoidal energy update to compression mu_np1 (see energy_update.hpp).
inline EnergyUpdate update_energy(const GruneisenParams& g, Real rho0, Real mu_np1, Real e_n,
                                  Real p_n, Real dv, Real q_n = 0, Real q_np1 = 0,
                                  Real de_other = 0, Real p_min = -kInfinity) {
  return update_energy(split(g, rho0, mu_np1), e_n, p_n, dv, q_n, q_np1, de_other, p_min);
}

/// Batch pressure over n lanes.
inline void pressure_batch(const GruneisenParams& g, Real rho0, Index n, const Real* mu,
                           const Real* e, Real* p) {
  for (Index i = 0; i < n; ++i) p[i] = pressure(g, rho0, mu[i], e[i]);
}

}  // namespace pontoon::kernels::eos
