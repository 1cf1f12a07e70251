// SPDX-License-Identifier: MIT
/// @file
/// @brief SPH smoothing kernels W(r, h) and their gradients in 1, 2 and 3 dimensions.
///
/// Convention (LS-DYNA and thesis eq. 3.31): q = r / h, W = sigma_d / h^d * theta(q), support
/// radius `support * h` (2h for the cubic B-spline). The gradient with respect to x_i of
/// W(x_i - x_j, h) is returned as a scalar F such that grad_i W = F * (x_i - x_j); F is finite at
/// r = 0, so the inner loops need no division by r.
///
/// SPHKERN codes: 0 cubic B-spline (LS-DYNA default), 1 quintic spline (support 3h, Morris
/// 1996), 4 Wendland C2 (support 2h; a Pontoon extension code, LS-DYNA uses 2 and 3 for its
/// quadratic and quartic kernels, which are not provided).
#pragma once
#include <numbers>

#include "core/types.hpp"

namespace pontoon::kernels::sph {

enum class KernelKind : int { CubicBSpline = 0, Quintic = 1, WendlandC2 = 4 };

/// Cubic B-spline, thesis eq. 3.31 with the normalisation C = sigma_d / h^(d-1) folded in.
template <int D>
struct CubicBSpline {
  static_assert(D >= 1 && D <= 3);
  static constexpr Real support = 2;
  static constexpr Real sigma = D == 1 ? 2.0 / 3.0 : D == 2 ? 10.0 / (7.0 * std::numbers::pi) : 1.0 / std::numbers::pi;
  static Real theta(Real q) {
    if (q < 1) return 1 - 1.5 * q * q + 0.75 * q * q * q;
    if (q < 2) { const Real t = 2 - q; return 0.25 * t * t * t; }
    return 0;
  }
  /// theta'(q) / q.
  static Real dtheta_over_q(Real q) {
    if (q < 1) return -3 + 2.25 * q;
    if (q < 2) { const Real t = 2 - q; return -0.75 * t * t / q; }
    return 0;
  }
  static Real w(Real r, Real h) { const Real ih = 1 / h; return sigma * ipow<D>(ih) * theta(r * ih); }
  /// grad_i W = F * (x_i - x_j).
  static Real f(Real r, Real h) { const Real ih = 1 / h; return sigma * ipow<D + 2>(ih) * dtheta_over_q(r * ih); }
  /// Branch-free F for vectorised loops: r2 = r^2, r = sqrt(r2), ih = 1/h; 0 outside the support.
  static Real f_fast(Real r, Real ih) {
    const Real q = r * ih;
    const Real t = q < 2 ? 2 - q : 0;
    const Real inner = -3 + 2.25 * q;
    const Real outer = -0.75 * t * t / (q > 1 ? q : 1);
    return sigma * ipow<D + 2>(ih) * (q < 1 ? inner : outer);
  }
  /// Same from q = r/h, 1/h and 1/q (callers that share one division for several reciprocals).
  static Real f_q(Real q, Real ih, Real iq) {
    const Real t = q < 2 ? 2 - q : 0;
    return sigma * ipow<D + 2>(ih) * (q < 1 ? -3 + 2.25 * q : -0.75 * t * t * iq);
  }
  template <int P> static constexpr Real ipow(Real a) { Real r = 1; for (int k = 0; k < P; ++k) r *= a; return r; }
};

/// Quintic spline (Morris 1996), support 3h.
template <int D>
struct QuinticSpline {
  static_assert(D >= 1 && D <= 3);
  static constexpr Real support = 3;
  static constexpr Real sigma = D == 1 ? 1.0 / 120.0 : D == 2 ? 7.0 / (478.0 * std::numbers::pi) : 1.0 / (120.0 * std::numbers::pi);
  static Real p5(Real t) { return t > 0 ? t * t * t * t * t : 0; }
  static Real p4(Real t) { return t > 0 ? t * t * t * t : 0; }
  static Real theta(Real q) { return q < 3 ? p5(3 - q) - 6 * p5(2 - q) + 15 * p5(1 - q) : 0; }
  static Real dtheta_over_q(Real q) {
    if (q >= 3) return 0;
    if (q < 1e-6) return -120;  // limit theta''(0)
    return (-5 * p4(3 - q) + 30 * p4(2 - q) - 75 * p4(1 - q)) / q;
  }
  static Real w(Real r, Real h) { const Real ih = 1 / h; return sigma * CubicBSpline<D>::template ipow<D>(ih) * theta(r * ih); }
  static Real f(Real r, Real h) { const Real ih = 1 / h; return sigma * CubicBSpline<D>::template ipow<D + 2>(ih) * dtheta_over_q(r * ih); }
  static Real f_fast(Real r, Real ih) {
    const Real q = r * ih;
    const Real a = q < 3 ? 3 - q : 0, b = q < 2 ? 2 - q : 0, c = q < 1 ? 1 - q : 0;
    const Real num = -5 * a * a * a * a + 30 * b * b * b * b - 75 * c * c * c * c;
    const Real fq = q < 1e-6 ? Real(-120) : num / (q > 1e-6 ? q : 1);
    return sigma * CubicBSpline<D>::template ipow<D + 2>(ih) * fq;
  }
  static Real f_q(Real q, Real ih, Real iq) {
    const Real a = q < 3 ? 3 - q : 0, b = q < 2 ? 2 - q : 0, c = q < 1 ? 1 - q : 0;
    const Real num = -5 * a * a * a * a + 30 * b * b * b * b - 75 * c * c * c * c;
    return sigma * CubicBSpline<D>::template ipow<D + 2>(ih) * (q < 1e-6 ? Real(-120) : num * iq);
  }
};

/// Wendland C2, written on q in [0, 2] (support 2h like the cubic spline).
template <int D>
struct WendlandC2 {
  static_assert(D >= 1 && D <= 3);
  static constexpr Real support = 2;
  static constexpr Real sigma = D == 1 ? 5.0 / 8.0 : D == 2 ? 7.0 / (4.0 * std::numbers::pi) : 21.0 / (16.0 * std::numbers::pi);
  static Real theta(Real q) {
    if (q >= 2) return 0;
    const Real t = 1 - 0.5 * q;
    if constexpr (D == 1) return t * t * t * (1.5 * q + 1);
    else return t * t * t * t * (2 * q + 1);
  }
  static Real dtheta_over_q(Real q) {
    if (q >= 2) return 0;
    const Real t = 1 - 0.5 * q;
    if constexpr (D == 1) return -3 * t * t;
    else return -5 * t * t * t;
  }
  static Real w(Real r, Real h) { const Real ih = 1 / h; return sigma * CubicBSpline<D>::template ipow<D>(ih) * theta(r * ih); }
  static Real f(Real r, Real h) { const Real ih = 1 / h; return sigma * CubicBSpline<D>::template ipow<D + 2>(ih) * dtheta_over_q(r * ih); }
  static Real f_fast(Real r, Real ih) {
    const Real q = r * ih;
    const Real t = q < 2 ? 1 - 0.5 * q : 0;
    if constexpr (D == 1) return sigma * ih * ih * ih * (-3 * t * t);
    else return sigma * CubicBSpline<D>::template ipow<D + 2>(ih) * (-5 * t * t * t);
  }
  static Real f_q(Real q, Real ih, Real /*iq*/) { return f_fast(q / ih, ih); }
};

/// Support radius factor of a kernel code.
inline Real support_factor(KernelKind k) { return k == KernelKind::Quintic ? 3.0 : 2.0; }

}  // namespace pontoon::kernels::sph
