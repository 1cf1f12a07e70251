// SPDX-License-Identifier: MIT
/// @file
/// @brief Gauss quadrature of element mass moments.
#include "rigid/mass_properties.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace pontoon::rigid {

namespace {

constexpr Real kXi[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                            {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
const Real kG3[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
constexpr Real kW3[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};

}  // namespace

MassMoments hex_moments(const std::array<Vec3, 8>& x, Real rho) {
  MassMoments mm;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        const Real r = kG3[i], s = kG3[j], t = kG3[k];
        Mat3 jac = Mat3::Zero();
        Vec3 p = Vec3::Zero();
        for (int a = 0; a < 8; ++a) {
          const Real xr = kXi[a][0], xs = kXi[a][1], xt = kXi[a][2];
          const Real n = 0.125 * (1 + xr * r) * (1 + xs * s) * (1 + xt * t);
          const Vec3 dn(0.125 * xr * (1 + xs * s) * (1 + xt * t), 0.125 * xs * (1 + xr * r) * (1 + xt * t),
                        0.125 * xt * (1 + xr * r) * (1 + xs * s));
          p += n * x[a];
          jac += x[a] * dn.transpose();
        }
        const Real w = kW3[i] * kW3[j] * kW3[k] * std::abs(jac.determinant()) * rho;
        mm.add_point(w, p);
      }
  return mm;
}

MassMoments quad_moments(const std::array<Vec3, 4>& x, Real rho, Real t) {
  constexpr Real xi[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  MassMoments mm;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Real r = kG3[i], s = kG3[j];
      Vec3 p = Vec3::Zero(), dr = Vec3::Zero(), ds = Vec3::Zero();
      for (int a = 0; a < 4; ++a) {
        const Real n = 0.25 * (1 + xi[a][0] * r) * (1 + xi[a][1] * s);
        p += n * x[a];
        dr += 0.25 * xi[a][0] * (1 + xi[a][1] * s) * x[a];
        ds += 0.25 * xi[a][1] * (1 + xi[a][0] * r) * x[a];
      }
      const Vec3 nrm = dr.cross(ds);
      const Real area = nrm.norm();
      if (area <= 0) continue;
      const Real w = kW3[i] * kW3[j] * area * rho * t;
      mm.add_point(w, p);
      const Vec3 u = nrm / area;
      mm.second += w * (t * t / 12.0) * u * u.transpose();
    }
  return mm;
}

Real hex_volume(const std::array<Vec3, 8>& x) { return hex_moments(x, 1.0).m; }

}  // namespace pontoon::rigid
