// SPDX-License-Identifier: MIT
/// @file
/// @brief One-point (uniform-gradient, Flanagan-Belytschko) 8-node hexahedron, ELFORM 1.
///
/// Node order is LS-DYNA's: N1-N4 one face, N5-N8 the opposite face, with natural
/// coordinates (xi, eta, zeta) of kHexNodeXi. Nodal data are 3x8 matrices (column I = node I).
/// The B-matrix is the uniform (volume-averaged) gradient
///   b_iI = (1/V) int_V dN_I/dx_i dV = (1/V) dV/dx_iI,
/// evaluated exactly by 2x2x2 Gauss quadrature of cof(J) grad_xi N (the integrand is at most
/// quadratic per natural direction). It satisfies sum_I b_iI = 0 and sum_I b_iI x_jI = delta_ij,
/// so linear velocity fields give an exact constant D and rigid motions give D = 0.
/// Degenerate elements (wedges/tets written as hexes with repeated nodes) need no special
/// treatment: coincident nodes keep their own columns and the engine sums them when scattering.
/// Internal nodal force: f_I = -V sigma b_I (f is the force ON the node, to be added to the
/// external force).
#pragma once
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "core/types.hpp"
#include "kernels/voigt.hpp"

namespace pontoon::kernels::element {

/// 3x8 nodal array (coordinates, velocities, forces or gradients), column I = node I.
using Hex8Nodal = Eigen::Matrix<Real, 3, 8>;

/// Natural coordinates of the 8 nodes (LS-DYNA order).
inline constexpr Real kHexNodeXi[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                          {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

/// The six faces (node indices, 0-based), outward normal by the right-hand rule for a
/// positively oriented element.
inline constexpr int kHexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                        {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

/// Shape-function derivatives w.r.t. natural coordinates at (xi, eta, zeta): row k = d/dxi_k.
inline Eigen::Matrix<Real, 3, 8> hex8_natural_derivatives(Real xi, Real eta, Real zeta) {
  Eigen::Matrix<Real, 3, 8> d;
  for (int i = 0; i < 8; ++i) {
    const Real a = kHexNodeXi[i][0], b = kHexNodeXi[i][1], c = kHexNodeXi[i][2];
    d(0, i) = 0.125 * a * (1 + b * eta) * (1 + c * zeta);
    d(1, i) = 0.125 * b * (1 + a * xi) * (1 + c * zeta);
    d(2, i) = 0.125 * c * (1 + a * xi) * (1 + b * eta);
  }
  return d;
}

/// Jacobian J_ik = dx_i/dxi_k from natural derivatives.
inline Mat3 hex8_jacobian(const Hex8Nodal& x, const Eigen::Matrix<Real, 3, 8>& dn) {
  return x * dn.transpose();
}

/// Cofactor matrix det(J) J^-T, columns (x_eta x x_zeta, x_zeta x x_xi, x_xi x x_eta).
inline Mat3 cofactor3(const Mat3& j) {
  Mat3 c;
  c.col(0) = j.col(1).cross(j.col(2));
  c.col(1) = j.col(2).cross(j.col(0));
  c.col(2) = j.col(0).cross(j.col(1));
  return c;
}

/// Uniform gradient and volume.
struct Hex8Gradient {
  Hex8Nodal b = Hex8Nodal::Zero();  ///< b(i, I) = (1/V) int dN_I/dx_i dV
  Real volume = 0;                   ///< exact volume of the trilinear element
};

/// Gauss abscissa 1/sqrt(3) of the 2-point rule.
inline constexpr Real kGauss2 = 0.57735026918962576451;

/// Exact volume (2x2x2 Gauss of det J).
inline Real hex8_volume(const Hex8Nodal& x) {
  Real v = 0;
  for (int g = 0; g < 8; ++g) {
    const auto dn = hex8_natural_derivatives(kGauss2 * kHexNodeXi[g][0], kGauss2 * kHexNodeXi[g][1],
                                             kGauss2 * kHexNodeXi[g][2]);
    v += hex8_jacobian(x, dn).determinant();
  }
  return v;
}

/// Uniform-gradient B-matrix and volume. volume <= 0 flags an inverted element (b is then
/// left unscaled: b = dV/dx).
inline Hex8Gradient hex8_uniform_gradient(const Hex8Nodal& x) {
  Hex8Gradient r;
  Hex8Nodal dvdx = Hex8Nodal::Zero();
  for (int g = 0; g < 8; ++g) {
    const auto dn = hex8_natural_derivatives(kGauss2 * kHexNodeXi[g][0], kGauss2 * kHexNodeXi[g][1],
                                             kGauss2 * kHexNodeXi[g][2]);
    const Mat3 j = hex8_jacobian(x, dn);
    r.volume += j.determinant();
    dvdx.noalias() += cofactor3(j) * dn;
  }
  r.b = r.volume > 0 ? Hex8Nodal(dvdx / r.volume) : dvdx;
  return r;
}

/// Shape-function gradients at the centroid, J0^-T grad_xi N(0). Equal to the uniform gradient
/// for parallelepipeds only.
inline Hex8Nodal hex8_centroid_gradient(const Hex8Nodal& x) {
  const auto dn = hex8_natural_derivatives(0, 0, 0);
  const Mat3 j = hex8_jacobian(x, dn);
  return j.inverse().transpose() * dn;
}

/// Velocity gradient L_ij = sum_I v_iI b_jI.
inline Mat3 hex8_velocity_gradient(const Hex8Nodal& b, const Hex8Nodal& v) {
  return v * b.transpose();
}

/// Rate of deformation D = sym(L) and spin W = skew(L).
inline void hex8_rate_and_spin(const Hex8Nodal& b, const Hex8Nodal& v, Mat3& d, Mat3& w) {
  const Mat3 l = hex8_velocity_gradient(b, v);
  d = 0.5 * (l + l.transpose());
  w = 0.5 * (l - l.transpose());
}

/// Rate of deformation as an engineering-shear Voigt vector.
inline Voigt6 hex8_strain_rate(const Hex8Nodal& b, const Hex8Nodal& v) {
  return strain_to_voigt(hex8_velocity_gradient(b, v));
}

/// Internal nodal forces f_I = -V sigma b_I (sigma tensor-shear Voigt).
inline Hex8Nodal hex8_internal_force(const Hex8Nodal& b, Real volume, const Voigt6& sigma) {
  return -volume * (voigt_to_stress(sigma) * b);
}

/// Area of face f (1/2 |d1 x d2|, the diagonal cross product: exact for planar faces).
inline Real hex8_face_area(const Hex8Nodal& x, int f) {
  const Vec3 d1 = x.col(kHexFaces[f][2]) - x.col(kHexFaces[f][0]);
  const Vec3 d2 = x.col(kHexFaces[f][3]) - x.col(kHexFaces[f][1]);
  return 0.5 * d1.cross(d2).norm();
}

/// LS-DYNA characteristic length for ELFORM 1 solids: L = V / (largest face area).
/// Collapsed faces (degenerate wedges/tets) have zero area and do not affect the maximum.
inline Real hex8_characteristic_length(const Hex8Nodal& x, Real volume) {
  Real amax = 0;
  for (int f = 0; f < 6; ++f) {
    const Real a = hex8_face_area(x, f);
    if (a > amax) amax = a;
  }
  return amax > 0 ? volume / amax : 0.0;
}

/// Minimum altitude of a 4-node tetrahedron (LS-DYNA tet characteristic length), for callers
/// that treat hex-degenerate tets as tets.
inline Real tet4_min_altitude(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Real v6 = std::abs((b - a).dot((c - a).cross(d - a)));  // 6 V
  const Vec3* p[4] = {&a, &b, &c, &d};
  const int fc[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  Real amax = 0;  // largest face area x 2
  for (auto& f : fc) {
    const Real a2 = (*p[f[1]] - *p[f[0]]).cross(*p[f[2]] - *p[f[0]]).norm();
    if (a2 > amax) amax = a2;
  }
  return amax > 0 ? v6 / amax : 0.0;  // h = 3V / A = 6V / (2A)
}

/// Batch kinematics over n elements: coordinates and velocities in, B, V, D, W out.
inline void hex8_kinematics_batch(Index n, const Hex8Nodal* x, const Hex8Nodal* v, Hex8Nodal* b,
                                  Real* volume, Mat3* d, Mat3* w) {
  for (Index e = 0; e < n; ++e) {
    const Hex8Gradient g = hex8_uniform_gradient(x[e]);
    b[e] = g.b;
    volume[e] = g.volume;
    hex8_rate_and_spin(g.b, v[e], d[e], w[e]);
  }
}

}  // namespace pontoon::kernels::element
