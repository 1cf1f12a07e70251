// SPDX-License-Identifier: MIT
/// @file
/// @brief Closed-form volume derivative dV/dx of the trilinear hexahedron: the same uniform
/// gradient b = (dV/dx) / V as hex8_uniform_gradient() (hex8.hpp) in about a quarter of the work.
///
/// Flanagan and Belytschko (1981) give b_iI as a sum of products of coordinate differences; the
/// form used here evaluates, for each node, one cyclic expression of six neighbour coordinates
/// (the node ordering of LS-DYNA: N1-N4 one face, N5-N8 the opposite face). The volume follows
/// from Euler's theorem for the cubic V(x): V = (1/3) sum_I x_I . dV/dx_I.
#pragma once
#include "core/types.hpp"
#include "kernels/element/hex8.hpp"

namespace pontoon::kernels::element {

namespace detail {
/// d V / d x of one node from the coordinates of its neighbours (see hex8_volume_derivative).
inline void hex8_volume_derivative_node(const Real* x, const Real* y, const Real* z, const int (&k)[6], Real& dx,
                                        Real& dy, Real& dz) {
  const Real x0 = x[k[0]], x1 = x[k[1]], x2 = x[k[2]], x3 = x[k[3]], x4 = x[k[4]], x5 = x[k[5]];
  const Real y0 = y[k[0]], y1 = y[k[1]], y2 = y[k[2]], y3 = y[k[3]], y4 = y[k[4]], y5 = y[k[5]];
  const Real z0 = z[k[0]], z1 = z[k[1]], z2 = z[k[2]], z3 = z[k[3]], z4 = z[k[4]], z5 = z[k[5]];
  constexpr Real twelfth = 1.0 / 12.0;
  dx = twelfth * ((y1 + y2) * (z0 + z1) - (y0 + y1) * (z1 + z2) + (y0 + y4) * (z3 + z4) - (y3 + y4) * (z0 + z4) -
                  (y2 + y5) * (z3 + z5) + (y3 + y5) * (z2 + z5));
  dy = twelfth * (-(x1 + x2) * (z0 + z1) + (x0 + x1) * (z1 + z2) - (x0 + x4) * (z3 + z4) + (x3 + x4) * (z0 + z4) +
                  (x2 + x5) * (z3 + z5) - (x3 + x5) * (z2 + z5));
  dz = twelfth * (-(y1 + y2) * (x0 + x1) + (y0 + y1) * (x1 + x2) - (y0 + y4) * (x3 + x4) + (y3 + y4) * (x0 + x4) +
                  (y2 + y5) * (x3 + x5) - (y3 + y5) * (x2 + x5));
}

/// Neighbour lists: row I gives the six nodes whose coordinates enter dV/dx_I.
inline constexpr int kHexVolumeDerivativeNodes[8][6] = {
    {1, 2, 3, 4, 5, 7}, {2, 3, 0, 5, 6, 4}, {3, 0, 1, 6, 7, 5}, {0, 1, 2, 7, 4, 6},
    {7, 6, 5, 0, 3, 1}, {4, 7, 6, 1, 0, 2}, {5, 4, 7, 2, 1, 3}, {6, 5, 4, 3, 2, 0}};
}  // namespace detail

/// dV/dx (3x8, column I = node I) and the volume of a trilinear hexahedron.
inline Real hex8_volume_derivative(const Hex8Nodal& x, Hex8Nodal& dvdx) {
  Real xs[8], ys[8], zs[8];
  for (int a = 0; a < 8; ++a) {
    xs[a] = x(0, a);
    ys[a] = x(1, a);
    zs[a] = x(2, a);
  }
  for (int a = 0; a < 8; ++a)
    detail::hex8_volume_derivative_node(xs, ys, zs, detail::kHexVolumeDerivativeNodes[a], dvdx(0, a), dvdx(1, a),
                                        dvdx(2, a));
  return (x.array() * dvdx.array()).sum() / 3.0;
}

/// Uniform gradient and volume, equal to hex8_uniform_gradient() (volume <= 0: b = dV/dx).
inline Hex8Gradient hex8_uniform_gradient_fast(const Hex8Nodal& x) {
  Hex8Gradient r;
  r.volume = hex8_volume_derivative(x, r.b);
  if (r.volume > 0) r.b /= r.volume;
  return r;
}

}  // namespace pontoon::kernels::element
