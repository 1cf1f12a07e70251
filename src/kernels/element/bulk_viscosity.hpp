// SPDX-License-Identifier: MIT
/// @file
/// @brief LS-DYNA artificial bulk viscosity for solids and its effect on the stable time step.
///
///   q = rho l (Q1 l D_kk^2 - Q2 c D_kk)   if D_kk < 0 (compression), else q = 0,
/// D_kk = trace of the rate of deformation, l = element length (cube root of the volume in
/// LS-DYNA's bulk viscosity; the time-step length may be passed instead), c = sound speed,
/// defaults Q1 = 1.5, Q2 = 0.06 (*CONTROL_BULK_VISCOSITY). q is a pressure (compression
/// positive): the element stress used for the internal forces is sigma - q I, and its work
/// -q dV enters the internal energy.
/// Stable time step of a solid with bulk viscosity:
///   dt = l / (Q + sqrt(Q^2 + c^2)),   Q = Q2 c + Q1 l |D_kk| if D_kk < 0, else 0,
/// which reduces to l/c without compression.
#pragma once
#include <cmath>

#include "core/types.hpp"

namespace pontoon::kernels::element {

inline constexpr Real kDefaultQ1 = 1.5;   ///< default quadratic coefficient
inline constexpr Real kDefaultQ2 = 0.06;  ///< default linear coefficient

/// Bulk-viscosity pressure (>= 0 in compression, 0 in expansion).
inline Real bulk_viscosity(Real q1, Real q2, Real rho, Real l, Real c, Real dkk) {
  if (dkk >= 0) return 0.0;
  return rho * l * (q1 * l * dkk * dkk - q2 * c * dkk);
}

/// Length used by the bulk viscosity of a 3-D solid: cube root of the volume.
inline Real bulk_viscosity_length(Real volume) { return std::cbrt(volume); }

/// Stable time step with bulk viscosity, l / (Q + sqrt(Q^2 + c^2)).
inline Real stable_time_step(Real l, Real c, Real q1, Real q2, Real dkk) {
  const Real q = dkk < 0 ? q2 * c + q1 * l * (-dkk) : 0.0;
  const Real den = q + std::sqrt(q * q + c * c);
  return den > 0 ? l / den : kInfinity;
}

/// Batch bulk viscosity over n lanes.
inline void bulk_viscosity_batch(Real q1, Real q2, Index n, const Real* rho, const Real* l,
                                 const Real* c, const Real* dkk, Real* q) {
  for (Index i = 0; i < n; ++i) q[i] = bulk_viscosity(q1, q2, rho[i], l[i], c[i], dkk[i]);
}

}  // namespace pontoon::kernels::element
