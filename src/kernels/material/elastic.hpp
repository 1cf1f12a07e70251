// SPDX-License-Identifier: MIT
/// @file
/// @brief *MAT_ELASTIC (*MAT_001): isotropic hypoelastic stress update and elastic constants.
///
/// sigma_{n+1} = sigma_n + lambda tr(deps) I + 2 G deps   (deps = D dt; the caller applies the
/// Jaumann rotation to sigma_n first). deps is an engineering-shear Voigt vector, sigma a
/// tensor-shear Voigt vector, so the shear update is d(sigma_xy) = G d(gamma_xy).
#pragma once
#include <cmath>

#include "core/types.hpp"
#include "kernels/material/params.hpp"
#include "kernels/voigt.hpp"

namespace pontoon::kernels::material {

/// Isotropic elastic constants derived from E and nu.
struct ElasticModuli {
  Real lambda = 0;  ///< Lame lambda = E nu / ((1+nu)(1-2nu))
  Real g = 0;       ///< shear modulus G = E / (2(1+nu))
  Real k = 0;       ///< bulk modulus K = E / (3(1-2nu))
};

inline ElasticModuli elastic_moduli(Real e, Real nu) {
  ElasticModuli m;
  m.g = e / (2.0 * (1.0 + nu));
  m.lambda = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  m.k = e / (3.0 * (1.0 - 2.0 * nu));
  return m;
}

/// Stress increment C : deps (deps engineering shear, result tensor shear).
inline Voigt6 elastic_stress_increment(Real lambda, Real g, const Voigt6& deps) {
  const Real lt = lambda * voigt_trace(deps);
  Voigt6 ds;
  ds << lt + 2.0 * g * deps[0], lt + 2.0 * g * deps[1], lt + 2.0 * g * deps[2], g * deps[3],
      g * deps[4], g * deps[5];
  return ds;
}

/// Hypoelastic update sigma += C : deps.
inline void elastic_update(const ElasticParams& m, const Voigt6& deps, Voigt6& sigma) {
  const ElasticModuli em = elastic_moduli(m.e, m.pr);
  sigma += elastic_stress_increment(em.lambda, em.g, deps);
}

/// Batch hypoelastic update over n lanes.
inline void elastic_update_batch(const ElasticParams& m, Index n, const Voigt6* deps, Voigt6* sigma) {
  const ElasticModuli em = elastic_moduli(m.e, m.pr);
  for (Index i = 0; i < n; ++i) sigma[i] += elastic_stress_increment(em.lambda, em.g, deps[i]);
}

/// Dilatational (solid) wave speed sqrt((lambda + 2G)/rho), the sound speed of the solid
/// time step. For shells the plane-stress speed sqrt(E/(rho (1-nu^2))) is used instead.
inline Real elastic_wave_speed(Real e, Real nu, Real rho) {
  const ElasticModuli em = elastic_moduli(e, nu);
  return std::sqrt((em.lambda + 2.0 * em.g) / rho);
}
inline Real elastic_wave_speed(const ElasticParams& m) { return elastic_wave_speed(m.e, m.pr, m.ro); }

/// Plane-stress wave speed sqrt(E/(rho (1-nu^2))) (shell time step).
inline Real plane_stress_wave_speed(Real e, Real nu, Real rho) {
  return std::sqrt(e / (rho * (1.0 - nu * nu)));
}

}  // namespace pontoon::kernels::material
