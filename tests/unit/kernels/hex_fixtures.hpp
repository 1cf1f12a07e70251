// SPDX-License-Identifier: MIT
/// @file
/// @brief Shared element geometries for the hexahedron kernel tests.
#pragma once
#include "kernels/element/hex8.hpp"

namespace pontoon::test {

using kernels::element::Hex8Nodal;

/// Axis-aligned box [0,a]x[0,b]x[0,c] in LS-DYNA node order.
inline Hex8Nodal box(Real a, Real b, Real c) {
  Hex8Nodal x;
  for (int i = 0; i < 8; ++i) {
    x(0, i) = kernels::element::kHexNodeXi[i][0] > 0 ? a : 0.0;
    x(1, i) = kernels::element::kHexNodeXi[i][1] > 0 ? b : 0.0;
    x(2, i) = kernels::element::kHexNodeXi[i][2] > 0 ? c : 0.0;
  }
  return x;
}

/// A strongly distorted (warped faces, non-affine) hexahedron with positive Jacobian.
inline Hex8Nodal distorted() {
  Hex8Nodal x = box(1.0, 1.2, 0.9);
  const Real d[8][3] = {{0.05, -0.03, 0.02}, {0.1, 0.04, -0.06}, {-0.07, 0.15, 0.03},
                        {0.02, -0.08, 0.11}, {-0.04, 0.06, -0.09}, {0.12, -0.05, 0.07},
                        {0.2, 0.1, 0.25},    {-0.1, 0.03, -0.04}};
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k) x(k, i) += d[i][k];
  return x;
}

/// Linear field u(x) = u0 + A x at the nodes.
inline Hex8Nodal linear_field(const Hex8Nodal& x, const Vec3& u0, const Mat3& a) {
  Hex8Nodal v;
  for (int i = 0; i < 8; ++i) v.col(i) = u0 + a * x.col(i);
  return v;
}

inline Mat3 sample_gradient() {
  Mat3 a;
  a << 0.3, -1.2, 0.5, 0.7, -0.4, 0.9, -0.6, 0.25, 0.15;
  return a;
}

}  // namespace pontoon::test
