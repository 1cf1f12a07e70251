// SPDX-License-Identifier: MIT
/// @file
/// @brief J2 radial-return building blocks shared by *MAT_003 and *MAT_024.
///
/// Notation: s deviatoric stress, alpha back stress (deviatoric, tensor shear), xi = s - alpha,
/// q = sqrt(3/2 xi:xi) the equivalent stress, epsp the effective plastic strain. For a trial
/// state with q_tr above the current yield stress the return along xi_tr gives
///   s = s_tr - 3 G dlam xi_tr / q_tr,  alpha += H_k dlam xi_tr / q_tr,  q = q_tr - (3G + H_k) dlam.
#pragma once
#include <cmath>

#include "core/types.hpp"
#include "kernels/voigt.hpp"

namespace pontoon::kernels::material {

/// Outcome of a plasticity update.
struct PlasticResult {
  bool yielded = false;  ///< plastic flow occurred in this step
  bool failed = false;   ///< effective plastic strain reached the failure strain
  Real deps_p = 0;       ///< effective plastic strain increment of the step
  Real q_trial = 0;      ///< trial equivalent stress (diagnostic)
};

/// Cowper-Symonds yield scale 1 + (rate/C)^(1/P); 1 when C <= 0 or P <= 0 or rate <= 0.
inline Real cowper_symonds_factor(Real c, Real p, Real rate) {
  if (c <= 0 || p <= 0 || rate <= 0) return 1.0;
  return 1.0 + std::pow(rate / c, 1.0 / p);
}

/// Plastic hardening modulus from the tangent modulus: Ep = E Et / (E - Et).
inline Real hardening_modulus(Real e, Real etan) { return e > etan ? e * etan / (e - etan) : 0.0; }

/// Apply the return: given the trial stress, back stress, trial xi and dlam, update in place.
inline void j2_apply_return(Voigt6& sigma, Voigt6& back, const Voigt6& xi_tr, Real q_tr, Real g,
                            Real h_kin, Real dlam) {
  const Real f = dlam / q_tr;
  Voigt6 dir = xi_tr;  // deviatoric
  sigma -= (3.0 * g * f) * dir;
  back += (h_kin * f) * dir;
}

/// Safeguarded Newton solve of g(x) = 0 on [0, hi] for a decreasing g with g(0) > 0 >= g(hi).
/// fn(x, gx, dgx) evaluates g and its derivative; Newton steps leaving the bracket are replaced
/// by bisection. tol_g is an absolute tolerance on g. Used by the viscoplastic (VP = 1) returns.
template <class F>
inline Real solve_decreasing(F&& fn, Real hi, Real tol_g) {
  Real lo = 0.0, x = hi;
  Real gx = 0, dg = 0;
  for (int it = 0; it < 200; ++it) {
    fn(x, gx, dg);
    if (std::abs(gx) <= tol_g) return x;
    if (gx > 0) lo = x; else hi = x;
    if (hi - lo <= 1e-16 * hi) return x;
    Real xn = (dg < 0 && std::isfinite(dg)) ? x - gx / dg : 0.5 * (lo + hi);
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    x = xn;
  }
  return x;
}

}  // namespace pontoon::kernels::material
