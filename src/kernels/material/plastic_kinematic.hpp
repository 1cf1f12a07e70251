// SPDX-License-Identifier: MIT
/// @file
/// @brief *MAT_PLASTIC_KINEMATIC (*MAT_003): bilinear J2 plasticity with isotropic/kinematic
///        mixing (BETA), Cowper-Symonds rate effect and failure strain FS.
///
/// Ep = E ETAN / (E - ETAN), isotropic part H_i = BETA Ep, kinematic part H_k = (1 - BETA) Ep
/// (Prager back stress d(alpha) = 2/3 H_k d(eps_p)).
/// VP = 0: yield = k (SIGY + H_i epsp) with k = 1 + (rate/SRC)^(1/SRP), rate = the effective
///         total strain rate supplied by the caller; closed-form return
///         dlam = (q_tr - k (SIGY + H_i epsp_n)) / (3G + H_k + k H_i).
/// VP = 1: viscoplastic, k uses the effective plastic strain rate dlam/dt; solved by a
///         safeguarded Newton iteration.
/// The caller rotates sigma and back (Jaumann) before calling.
#pragma once
#include <cmath>

#include "core/types.hpp"
#include "kernels/material/elastic.hpp"
#include "kernels/material/j2.hpp"
#include "kernels/material/params.hpp"
#include "kernels/voigt.hpp"

namespace pontoon::kernels::material {

/// Current yield stress (VP = 0 scaling) at effective plastic strain epsp and effective rate.
inline Real plastic_kinematic_yield(const PlasticKinematicParams& m, Real epsp, Real rate) {
  const Real hi = m.beta * hardening_modulus(m.e, m.etan);
  return cowper_symonds_factor(m.src, m.srp, rate) * (m.sigy + hi * epsp);
}

/// Stress update for one step.
/// @param deps   strain increment D dt (engineering shear)
/// @param rate   effective total strain rate (VP = 0), e.g. effective_strain_rate(D)
/// @param dt     step (used by VP = 1 only)
/// @param sigma  in: rotated stress at n; out: stress at n+1 (tensor shear)
/// @param back   in/out: back stress (tensor shear, deviatoric)
/// @param epsp   in/out: effective plastic strain
inline PlasticResult plastic_kinematic_update(const PlasticKinematicParams& m, const Voigt6& deps,
                                              Real rate, Real dt, Voigt6& sigma, Voigt6& back,
                                              Real& epsp) {
  PlasticResult r;
  const ElasticModuli em = elastic_moduli(m.e, m.pr);
  sigma += elastic_stress_increment(em.lambda, em.g, deps);
  const Real ep = hardening_modulus(m.e, m.etan);
  const Real h_iso = m.beta * ep;
  const Real h_kin = (1.0 - m.beta) * ep;
  const Voigt6 xi = voigt_deviator(sigma) - back;
  const Real q_tr = std::sqrt(1.5 * stress_double_dot(xi));
  r.q_trial = q_tr;
  const bool viscoplastic = m.vp == 1.0 && m.src > 0 && m.srp > 0 && dt > 0;
  const Real k = viscoplastic ? 1.0 : cowper_symonds_factor(m.src, m.srp, rate);
  const Real sy = k * (m.sigy + h_iso * epsp);
  if (q_tr > sy) {
    Real dlam = (q_tr - sy) / (3.0 * em.g + h_kin + k * h_iso);
    if (viscoplastic) {
      const Real g3 = 3.0 * em.g + h_kin;
      const Real s0 = m.sigy + h_iso * epsp;
      auto fn = [&](Real x, Real& gx, Real& dg) {
        const Real base = x > 0 ? std::pow(x / (dt * m.src), 1.0 / m.srp) : 0.0;
        const Real sx = s0 + h_iso * x;
        gx = q_tr - g3 * x - (1.0 + base) * sx;
        dg = -g3 - (1.0 + base) * h_iso - (x > 0 ? base / (m.srp * x) * sx : kInfinity);
      };
      dlam = solve_decreasing(fn, dlam, 1e-14 * q_tr);
    }
    j2_apply_return(sigma, back, xi, q_tr, em.g, h_kin, dlam);
    epsp += dlam;
    r.yielded = true;
    r.deps_p = dlam;
  }
  r.failed = m.fs > 0 && epsp >= m.fs;
  return r;
}

}  // namespace pontoon::kernels::material
