// SPDX-License-Identifier: MIT
/// @file
/// @brief Voigt-vector helpers shared by the material and element kernels.
///
/// Conventions (LS-DYNA order xx yy zz xy yz zx):
///  - stress-like Voigt vectors (Cauchy stress, back stress) hold tensor components;
///  - strain-like Voigt vectors (strain increments, strain rates) hold engineering shear
///    (gamma_xy = 2 eps_xy), so that sigma . deps is the work per unit volume.
#pragma once
#include <cmath>

#include "core/types.hpp"

namespace pontoon::kernels {

/// Stress-like tensor -> Voigt (tensor shear).
inline Voigt6 stress_to_voigt(const Mat3& s) {
  Voigt6 v;
  v << s(0, 0), s(1, 1), s(2, 2), 0.5 * (s(0, 1) + s(1, 0)), 0.5 * (s(1, 2) + s(2, 1)),
      0.5 * (s(2, 0) + s(0, 2));
  return v;
}

/// Voigt (tensor shear) -> symmetric stress-like tensor.
inline Mat3 voigt_to_stress(const Voigt6& v) {
  Mat3 s;
  s << v[0], v[3], v[5], v[3], v[1], v[4], v[5], v[4], v[2];
  return s;
}

/// Strain-like tensor (symmetric part is used) -> Voigt with engineering shear.
inline Voigt6 strain_to_voigt(const Mat3& e) {
  Voigt6 v;
  v << e(0, 0), e(1, 1), e(2, 2), e(0, 1) + e(1, 0), e(1, 2) + e(2, 1), e(2, 0) + e(0, 2);
  return v;
}

/// Voigt with engineering shear -> symmetric strain-like tensor.
inline Mat3 voigt_to_strain(const Voigt6& v) {
  Mat3 e;
  e << v[0], 0.5 * v[3], 0.5 * v[5], 0.5 * v[3], v[1], 0.5 * v[4], 0.5 * v[5], 0.5 * v[4], v[2];
  return e;
}

/// Trace of a Voigt vector (either convention).
inline Real voigt_trace(const Voigt6& v) { return v[0] + v[1] + v[2]; }

/// Deviatoric part of a Voigt vector (either convention: only normals change).
inline Voigt6 voigt_deviator(const Voigt6& v) {
  Voigt6 d = v;
  const Real m = voigt_trace(v) / 3.0;
  d[0] -= m;
  d[1] -= m;
  d[2] -= m;
  return d;
}

/// s:s for a stress-like Voigt vector (tensor shear).
inline Real stress_double_dot(const Voigt6& s) {
  return s[0] * s[0] + s[1] * s[1] + s[2] * s[2] +
         2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
}

/// sigma:eps with sigma tensor-shear and eps engineering-shear Voigt vectors.
inline Real stress_dot_strain(const Voigt6& s, const Voigt6& e) { return s.dot(e); }

/// Pressure of a stress state, compression positive: p = -tr(sigma)/3.
inline Real stress_pressure(const Voigt6& s) { return -voigt_trace(s) / 3.0; }

/// von Mises equivalent stress sqrt(3/2 s':s').
inline Real von_mises(const Voigt6& s) { return std::sqrt(1.5 * stress_double_dot(voigt_deviator(s))); }

/// Effective (von Mises equivalent) strain rate sqrt(2/3 d':d') of an engineering-shear
/// strain-rate Voigt vector.
inline Real effective_strain_rate(const Voigt6& d) {
  const Voigt6 dd = voigt_deviator(d);
  const Real s = dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2] +
                 0.5 * (dd[3] * dd[3] + dd[4] * dd[4] + dd[5] * dd[5]);
  return std::sqrt(2.0 / 3.0 * s);
}

/// Effective strain rate of a rate-of-deformation tensor (symmetric part used).
inline Real effective_strain_rate(const Mat3& d) { return effective_strain_rate(strain_to_voigt(d)); }

}  // namespace pontoon::kernels
