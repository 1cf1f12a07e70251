// SPDX-License-Identifier: MIT
/// @file
/// @brief Fully integrated selectively reduced 8-node hexahedron (ELFORM 2).
///
/// 2x2x2 Gauss points g with gradients G_g = grad_x N(g) and weights w_g = det J(g). The
/// deviatoric strain rate is taken at each Gauss point and the volumetric part from the
/// volume-averaged (one-point, uniform) gradient bbar = (1/V) sum_g w_g G_g:
///   L_g = v G_g^T,  Lbar = v bbar^T,
///   D_g = dev(sym L_g) + tr(Lbar)/3 I,   W_g = skew(L_g).
/// Internal force (the transpose of that operator):
///   f_I = -sum_g w_g [ dev(sigma_g) G_gI + tr(sigma_g)/3 bbar_I ].
/// For a uniform stress this is -V sigma bbar_I, the one-point force. No hourglass control is
/// needed.
#pragma once
#include "core/types.hpp"
#include "kernels/element/hex8.hpp"
#include "kernels/voigt.hpp"

namespace pontoon::kernels::element {

/// Gauss-point operators of an ELFORM 2 hexahedron.
struct Hex8FullOperator {
  Hex8Nodal grad[8];               ///< G_g(i, I) = dN_I/dx_i at Gauss point g
  Real weight[8] = {};             ///< w_g = det J(g) (unit Gauss weights)
  Hex8Nodal bbar = Hex8Nodal::Zero();  ///< volume-averaged gradient
  Real volume = 0;                 ///< sum_g w_g
  bool valid = true;               ///< false when some det J(g) <= 0
};

/// Natural coordinates of Gauss point g (same sign pattern as node g).
inline Vec3 hex8_gauss_point(int g) {
  return Vec3(kGauss2 * kHexNodeXi[g][0], kGauss2 * kHexNodeXi[g][1], kGauss2 * kHexNodeXi[g][2]);
}

/// Build the operators from nodal coordinates.
inline Hex8FullOperator hex8_full_operator(const Hex8Nodal& x) {
  Hex8FullOperator op;
  for (int g = 0; g < 8; ++g) {
    const Vec3 p = hex8_gauss_point(g);
    const auto dn = hex8_natural_derivatives(p[0], p[1], p[2]);
    const Mat3 j = hex8_jacobian(x, dn);
    const Real det = j.determinant();
    const Mat3 cof = cofactor3(j);
    op.weight[g] = det;
    op.volume += det;
    op.bbar.noalias() += cof * dn;
    if (det > 0) {
      op.grad[g] = (cof / det) * dn;
    } else {
      op.grad[g].setZero();
      op.valid = false;
    }
  }
  if (op.volume > 0) op.bbar /= op.volume;
  return op;
}

/// Selectively reduced rate of deformation at Gauss point g.
inline Mat3 hex8_full_rate(const Hex8FullOperator& op, int g, const Hex8Nodal& v) {
  const Mat3 l = v * op.grad[g].transpose();
  Mat3 d = 0.5 * (l + l.transpose());
  const Real tr_bar = (v * op.bbar.transpose()).trace();
  d.diagonal().array() += (tr_bar - d.trace()) / 3.0;
  return d;
}

/// Spin at Gauss point g.
inline Mat3 hex8_full_spin(const Hex8FullOperator& op, int g, const Hex8Nodal& v) {
  const Mat3 l = v * op.grad[g].transpose();
  return 0.5 * (l - l.transpose());
}

/// Internal nodal forces from the 8 Gauss-point stresses (tensor-shear Voigt).
inline Hex8Nodal hex8_full_internal_force(const Hex8FullOperator& op, const Voigt6* sigma) {
  Hex8Nodal f = Hex8Nodal::Zero();
  Real mean = 0;
  for (int g = 0; g < 8; ++g) {
    Mat3 s = voigt_to_stress(sigma[g]);
    const Real m = s.trace() / 3.0;
    s.diagonal().array() -= m;
    f.noalias() -= op.weight[g] * (s * op.grad[g]);
    mean += op.weight[g] * m;
  }
  f -= mean * op.bbar;
  return f;
}

}  // namespace pontoon::kernels::element
