// SPDX-License-Identifier: MIT
/// @file
/// @brief Hourglass control of the one-point hexahedron (*HOURGLASS IHQ 1-5).
///
/// Base vectors Gamma_a (a = 1..4) are the nodal values of xi*eta, eta*zeta, zeta*xi and
/// xi*eta*zeta. Flanagan-Belytschko shape vectors
///   gamma_aI = Gamma_aI - (sum_J Gamma_aJ x_iJ) b_iI
/// are orthogonal to every linear field (sum_I gamma_aI = 0, sum_I gamma_aI x_jI = 0).
/// Hourglass velocities qdot_ia = sum_I v_iI g_aI with g = Gamma (IHQ 1) or gamma (IHQ 2-5).
///
/// Viscous forms (IHQ 1, 2, 3): f_iI = -a_h sum_a qdot_ia g_aI, a_h = QM rho c V^(2/3) / 4.
///   IHQ 1 (LS-DYNA default, QM = 0.1) uses Gamma, so it is orthogonal to linear fields only on
///   parallelepipeds; IHQ 2 and 3 use gamma. IHQ 3 (exact volume integration) is evaluated with
///   the one-point form of IHQ 2.
/// Stiffness forms (IHQ 4, 5): hourglass generalised forces Q (3x4 history) accumulate
///   Q += k qdot dt, k = QM rho c^2 V (sum b_iI b_iI) / 6, f_iI = -sum_a Q_ia gamma_aI.
///   The scaling equals QM rho c^2 h / 4 on a cube of side h (the viscous form's a_h with
///   c dt -> h); IHQ 5 is evaluated like IHQ 4. rho c^2 is lambda + 2 mu for an elastic solid.
/// The returned energy increment is the work done against the hourglass forces over dt
/// (dissipated for the viscous forms, stored elastic energy change for the stiffness forms).
/// IHQ 6 (Belytschko-Bindeman assumed strain) and higher are not implemented: the dispatcher
/// returns false for them.
#pragma once
#include <cmath>

#include "core/types.hpp"
#include "kernels/element/hex8.hpp"

namespace pontoon::kernels::element {

/// 4x8 hourglass shape-vector matrix (row a = mode a).
using HourglassVectors = Eigen::Matrix<Real, 4, 8>;
/// 3x4 hourglass generalised forces (stiffness-form history), column a = mode a.
using HourglassStress = Eigen::Matrix<Real, 3, 4>;

/// Base vectors Gamma (xi eta, eta zeta, zeta xi, xi eta zeta at the nodes).
inline HourglassVectors hourglass_base_vectors() {
  HourglassVectors g;
  for (int i = 0; i < 8; ++i) {
    const Real a = kHexNodeXi[i][0], b = kHexNodeXi[i][1], c = kHexNodeXi[i][2];
    g(0, i) = a * b;
    g(1, i) = b * c;
    g(2, i) = c * a;
    g(3, i) = a * b * c;
  }
  return g;
}

/// Flanagan-Belytschko shape vectors gamma = Gamma - (Gamma x^T) b.
inline HourglassVectors hourglass_shape_vectors(const Hex8Nodal& x, const Hex8Nodal& b) {
  const HourglassVectors gam = hourglass_base_vectors();
  const Eigen::Matrix<Real, 4, 3> gx = gam * x.transpose();  // (Gamma_a . x_i)
  return gam - gx * b;
}

/// Result of an hourglass evaluation.
struct HourglassResult {
  Hex8Nodal force = Hex8Nodal::Zero();  ///< nodal hourglass forces (add to the internal forces)
  Real energy = 0;                       ///< energy increment over dt (>= 0 for viscous forms)
};

/// Viscous hourglass coefficient a_h = QM rho c V^(2/3) / 4.
inline Real hourglass_viscous_coefficient(Real qm, Real rho, Real c, Real volume) {
  return 0.25 * qm * rho * c * std::cbrt(volume * volume);
}

/// Stiffness hourglass coefficient k = QM rho c^2 V (b:b) / 6.
inline Real hourglass_stiffness_coefficient(Real qm, Real rho, Real c, Real volume,
                                            const Hex8Nodal& b) {
  return qm * rho * c * c * volume * b.squaredNorm() / 6.0;
}

/// Viscous forms IHQ 1-3.
inline HourglassResult hourglass_viscous(int ihq, Real qm, Real rho, Real c, Real volume, Real dt,
                                         const Hex8Nodal& x, const Hex8Nodal& b,
                                         const Hex8Nodal& v) {
  const HourglassVectors g = ihq == 1 ? hourglass_base_vectors() : hourglass_shape_vectors(x, b);
  const HourglassStress qdot = v * g.transpose();
  const Real ah = hourglass_viscous_coefficient(qm, rho, c, volume);
  HourglassResult r;
  r.force = -ah * (qdot * g);
  r.energy = ah * qdot.squaredNorm() * dt;
  return r;
}

/// Stiffness forms IHQ 4-5; q_hg is the element's hourglass history (updated in place).
inline HourglassResult hourglass_stiffness(Real qm, Real rho, Real c, Real volume, Real dt,
                                           const Hex8Nodal& x, const Hex8Nodal& b,
                                           const Hex8Nodal& v, HourglassStress& q_hg) {
  const HourglassVectors g = hourglass_shape_vectors(x, b);
  const HourglassStress qdot = v * g.transpose();
  const Real k = hourglass_stiffness_coefficient(qm, rho, c, volume, b);
  const HourglassStress q_old = q_hg;
  q_hg += (k * dt) * qdot;
  HourglassResult r;
  r.force = -(q_hg * g);
  r.energy = 0.5 * ((q_old + q_hg).cwiseProduct(qdot)).sum() * dt;
  return r;
}

/// Dispatcher on IHQ (0 is treated as the LS-DYNA default 1). Returns false (and no force)
/// for unsupported types. q_hg is only used by the stiffness forms.
inline bool hourglass_force(int ihq, Real qm, Real rho, Real c, Real volume, Real dt,
                            const Hex8Nodal& x, const Hex8Nodal& b, const Hex8Nodal& v,
                            HourglassStress& q_hg, HourglassResult& out) {
  if (ihq == 0) ihq = 1;
  if (ihq >= 1 && ihq <= 3) {
    out = hourglass_viscous(ihq, qm, rho, c, volume, dt, x, b, v);
    return true;
  }
  if (ihq == 4 || ihq == 5) {
    out = hourglass_stiffness(qm, rho, c, volume, dt, x, b, v, q_hg);
    return true;
  }
  out = HourglassResult{};
  return false;
}

}  // namespace pontoon::kernels::element
