// SPDX-License-Identifier: MIT
/// @file
/// @brief *MAT_PIECEWISE_LINEAR_PLASTICITY (*MAT_024): isotropic J2 plasticity with a
///        piecewise-linear yield curve (or bilinear ETAN), Cowper-Symonds C/P, FAIL.
///
/// Yield stress sigma_y(epsp):
///  - a HardeningCurve (pointer + count of (epsp, sigma_y) points, e.g. the resolved LCSS curve
///    or EPS1..8/ES1..8): linear interpolation, last segment extrapolated, one point = constant;
///  - otherwise bilinear: SIGY + Ep epsp, Ep = E ETAN / (E - ETAN).
/// Rate: yield scaled by k = 1 + (rate/C)^(1/P) (VP = 0, rate = effective total strain rate),
/// or by a caller-supplied factor rate_scale > 0 (e.g. LCSR evaluated at the rate).
/// VP = 1 uses the plastic strain rate dlam/dt in the Cowper-Symonds factor (iterative).
/// The rate-independent return is exact: the segments are walked until the consistency
/// condition q_tr - 3G dlam = k sigma_y(epsp_n + dlam) is met on a segment.
#pragma once
#include <cmath>

#include "core/types.hpp"
#include "kernels/material/elastic.hpp"
#include "kernels/material/j2.hpp"
#include "kernels/material/params.hpp"
#include "kernels/voigt.hpp"

namespace pontoon::kernels::material {

/// Non-owning view of a yield curve: n points (eps[i], sig[i]) with increasing eps.
struct HardeningCurve {
  const Real* eps = nullptr;
  const Real* sig = nullptr;
  int n = 0;
};

/// The EPS/ES table of the parameters (n = 0 when bilinear).
inline HardeningCurve hardening_curve(const PiecewiseLinearParams& m) {
  return {m.eps, m.es, m.n_points};
}

/// Yield stress and slope of the static curve at epsp.
inline Real piecewise_yield(const PiecewiseLinearParams& m, const HardeningCurve& c, Real epsp,
                            Real* slope = nullptr) {
  if (c.n <= 0 || c.eps == nullptr || c.sig == nullptr) {
    const Real ep = hardening_modulus(m.e, m.etan);
    if (slope) *slope = ep;
    return m.sigy + ep * epsp;
  }
  if (c.n == 1) {
    if (slope) *slope = 0.0;
    return c.sig[0];
  }
  int j = 0;
  while (j < c.n - 2 && epsp >= c.eps[j + 1]) ++j;
  const Real h = (c.sig[j + 1] - c.sig[j]) / (c.eps[j + 1] - c.eps[j]);
  if (slope) *slope = h;
  return c.sig[j] + h * (epsp - c.eps[j]);
}

/// Rate-independent return increment for yield scale k (exact segment walk).
inline Real piecewise_return_increment(const PiecewiseLinearParams& m, const HardeningCurve& c,
                                       Real g, Real k, Real q_tr, Real epsp) {
  if (c.n <= 1 || c.eps == nullptr || c.sig == nullptr) {
    Real h = 0;
    const Real sy = piecewise_yield(m, c, epsp, &h);
    return (q_tr - k * sy) / (3.0 * g + k * h);
  }
  int j = 0;
  while (j < c.n - 2 && epsp >= c.eps[j + 1]) ++j;
  for (;;) {
    const Real h = (c.sig[j + 1] - c.sig[j]) / (c.eps[j + 1] - c.eps[j]);
    const Real sy = c.sig[j] + h * (epsp - c.eps[j]);
    const Real dlam = (q_tr - k * sy) / (3.0 * g + k * h);
    if (j == c.n - 2 || epsp + dlam <= c.eps[j + 1]) return dlam;
    ++j;
  }
}

/// Stress update for one step.
/// @param curve      yield curve (n = 0: bilinear SIGY/ETAN)
/// @param deps       strain increment D dt (engineering shear)
/// @param rate       effective total strain rate (VP = 0)
/// @param dt         step (VP = 1 only)
/// @param sigma      in: rotated stress at n; out: stress at n+1
/// @param epsp       in/out: effective plastic strain
/// @param rate_scale > 0: use this yield scale instead of Cowper-Symonds (LCSR)
inline PlasticResult piecewise_linear_update(const PiecewiseLinearParams& m,
                                             const HardeningCurve& curve, const Voigt6& deps,
                                             Real rate, Real dt, Voigt6& sigma, Real& epsp,
                                             Real rate_scale = 0) {
  PlasticResult r;
  const ElasticModuli em = elastic_moduli(m.e, m.pr);
  sigma += elastic_stress_increment(em.lambda, em.g, deps);
  const Voigt6 s = voigt_deviator(sigma);
  const Real q_tr = std::sqrt(1.5 * stress_double_dot(s));
  r.q_trial = q_tr;
  const bool viscoplastic = rate_scale <= 0 && m.vp == 1.0 && m.c > 0 && m.p > 0 && dt > 0;
  const Real k = rate_scale > 0 ? rate_scale
                 : viscoplastic ? 1.0
                                : cowper_symonds_factor(m.c, m.p, rate);
  const Real sy = k * piecewise_yield(m, curve, epsp);
  if (q_tr > sy) {
    Real dlam = piecewise_return_increment(m, curve, em.g, k, q_tr, epsp);
    if (viscoplastic) {
      const Real g3 = 3.0 * em.g;
      auto fn = [&](Real x, Real& gx, Real& dg) {
        Real h = 0;
        const Real sx = piecewise_yield(m, curve, epsp + x, &h);
        const Real base = x > 0 ? std::pow(x / (dt * m.c), 1.0 / m.p) : 0.0;
        gx = q_tr - g3 * x - (1.0 + base) * sx;
        dg = -g3 - (1.0 + base) * h - (x > 0 ? base / (m.p * x) * sx : kInfinity);
      };
      dlam = solve_decreasing(fn, dlam, 1e-14 * q_tr);
    }
    Voigt6 back = Voigt6::Zero();
    j2_apply_return(sigma, back, s, q_tr, em.g, 0.0, dlam);
    epsp += dlam;
    r.yielded = true;
    r.deps_p = dlam;
  }
  r.failed = m.fail > 0 && epsp >= m.fail;
  return r;
}

}  // namespace pontoon::kernels::material
