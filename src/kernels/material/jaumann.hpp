// SPDX-License-Identifier: MIT
/// @file
/// @brief Objective stress rotation by the spin W over a step (Jaumann rate).
///
/// Spin W = (L - L^T)/2 with L_ij = dv_i/dx_j. For a rigid rotation the Cauchy stress
/// (and any stress-like history, e.g. a back stress) rotates as sigma' = R sigma R^T with
/// R ~ exp(W dt), i.e. d(sigma)/dt = W sigma - sigma W (the Jaumann correction).
/// Three variants:
///  - jaumann_rotate():          Hughes-Winget, R = (I - W dt/2)^-1 (I + W dt/2); exactly
///                               orthogonal, so invariants are preserved to round-off (default);
///  - jaumann_rotate_exact():    R = exp(W dt) by Rodrigues' formula (also exactly orthogonal);
///  - jaumann_rotate_first_order(): sigma + (W sigma - sigma W) dt, the classic explicit form
///                               used by LS-DYNA solids (invariants drift at O(dt^2)).
#pragma once
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "core/types.hpp"
#include "kernels/voigt.hpp"

namespace pontoon::kernels::material {

/// Skew part of a velocity gradient: W = (L - L^T)/2.
inline Mat3 spin_tensor(const Mat3& l) { return 0.5 * (l - l.transpose()); }

/// Hughes-Winget incremental rotation R = (I - W dt/2)^-1 (I + W dt/2).
inline Mat3 hughes_winget_rotation(const Mat3& w, Real dt) {
  const Mat3 h = 0.5 * dt * w;
  const Mat3 a = Mat3::Identity() - h;
  return a.inverse() * (Mat3::Identity() + h);
}

/// Exact incremental rotation exp(W dt) (Rodrigues).
inline Mat3 spin_rotation_exact(const Mat3& w, Real dt) {
  const Mat3 k = dt * w;
  const Real theta = std::sqrt(k(2, 1) * k(2, 1) + k(0, 2) * k(0, 2) + k(1, 0) * k(1, 0));
  Real s, c;  // sin(t)/t and (1 - cos t)/t^2 with series near 0
  if (theta < 1e-4) {
    const Real t2 = theta * theta;
    s = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
    c = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
  } else {
    s = std::sin(theta) / theta;
    c = (1.0 - std::cos(theta)) / (theta * theta);
  }
  return Mat3::Identity() + s * k + c * (k * k);
}

/// Rotate a stress-like Voigt vector (tensor shear): R sigma R^T.
inline Voigt6 rotate_stress(const Voigt6& sigma, const Mat3& r) {
  return stress_to_voigt(r * voigt_to_stress(sigma) * r.transpose());
}

/// Default Jaumann rotation (Hughes-Winget, exactly orthogonal).
inline Voigt6 jaumann_rotate(const Voigt6& sigma, const Mat3& w, Real dt) {
  return rotate_stress(sigma, hughes_winget_rotation(w, dt));
}

/// Rotation with R = exp(W dt).
inline Voigt6 jaumann_rotate_exact(const Voigt6& sigma, const Mat3& w, Real dt) {
  return rotate_stress(sigma, spin_rotation_exact(w, dt));
}

/// First-order explicit Jaumann update sigma + (W sigma - sigma W) dt.
inline Voigt6 jaumann_rotate_first_order(const Voigt6& sigma, const Mat3& w, Real dt) {
  const Mat3 s = voigt_to_stress(sigma);
  return stress_to_voigt(s + dt * (w * s - s * w));
}

/// Batch default rotation of n stress vectors, each with its own spin, in place.
inline void jaumann_rotate_batch(Index n, Voigt6* sigma, const Mat3* w, Real dt) {
  for (Index i = 0; i < n; ++i) sigma[i] = jaumann_rotate(sigma[i], w[i], dt);
}

}  // namespace pontoon::kernels::material
