// SPDX-License-Identifier: MIT
/// @file
/// @brief *MAT_NULL (*MAT_009): EOS pressure with tension cutoff plus Newtonian viscosity.
///
/// sigma = -max(p_eos, PC) I + 2 MU dev(D)
/// LS-DYNA signs: pressure positive in compression, PC <= 0 is the most tensile pressure
/// allowed (p >= PC). PC is applied literally: PC = 0 (the default) admits no tension at all.
/// D is the rate of deformation as an engineering-shear Voigt vector; the deviatoric stress is
/// tensor-shear: s_xy = MU gamma_dot_xy.
#pragma once
#include "core/types.hpp"
#include "kernels/material/params.hpp"
#include "kernels/voigt.hpp"

namespace pontoon::kernels::material {

/// Pressure after the cutoff: max(p, PC).
inline Real null_pressure(const NullParams& m, Real p_eos) { return p_eos < m.pc ? m.pc : p_eos; }

/// Deviatoric viscous stress 2 MU dev(D) (tensor shear).
inline Voigt6 null_viscous_stress(const NullParams& m, const Voigt6& d) {
  const Voigt6 dd = voigt_deviator(d);
  Voigt6 s;
  s << 2.0 * m.mu * dd[0], 2.0 * m.mu * dd[1], 2.0 * m.mu * dd[2], m.mu * dd[3], m.mu * dd[4],
      m.mu * dd[5];
  return s;
}

/// Full Cauchy stress -max(p, PC) I + 2 MU dev(D).
inline Voigt6 null_stress(const NullParams& m, Real p_eos, const Voigt6& d) {
  Voigt6 s = null_viscous_stress(m, d);
  const Real p = null_pressure(m, p_eos);
  s[0] -= p;
  s[1] -= p;
  s[2] -= p;
  return s;
}

/// Viscous dissipation rate per unit current volume: s : D = 2 MU dev(D):dev(D) >= 0.
inline Real null_viscous_power(const NullParams& m, const Voigt6& d) {
  return stress_dot_strain(null_viscous_stress(m, d), d);
}

/// Erosion test on the relative volume V/V0: tension if TEROD > 0 and V/V0 > TEROD,
/// compression if CEROD > 0 and V/V0 < CEROD.
inline bool null_eroded(const NullParams& m, Real v_rel) {
  return (m.terod > 0 && v_rel > m.terod) || (m.cerod > 0 && v_rel < m.cerod);
}

/// Batch stress over n lanes.
inline void null_stress_batch(const NullParams& m, Index n, const Real* p_eos, const Voigt6* d,
                              Voigt6* sigma) {
  for (Index i = 0; i < n; ++i) sigma[i] = null_stress(m, p_eos[i], d[i]);
}

}  // namespace pontoon::kernels::material
