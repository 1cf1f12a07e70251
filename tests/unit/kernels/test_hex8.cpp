// SPDX-License-Identifier: MIT
/// @file
/// @brief Unit tests of the one-point hexahedron operators.
#include <gtest/gtest.h>

#include <cmath>

#include "hex_fixtures.hpp"
#include "kernels/element/hex8.hpp"
#include "kernels/voigt.hpp"

namespace el = pontoon::kernels::element;
namespace k = pontoon::kernels;
using el::Hex8Nodal;
using pontoon::Mat3;
using pontoon::Real;
using pontoon::Vec3;
using pontoon::Voigt6;
using namespace pontoon::test;

TEST(Hex8, GradientSumsAndLinearCompleteness) {
  for (const Hex8Nodal& x : {box(1, 2, 3), distorted()}) {
    const auto g = el::hex8_uniform_gradient(x);
    ASSERT_GT(g.volume, 0);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(g.b.row(i).sum(), 0.0, 1e-14);
    const Mat3 bx = g.b * x.transpose();  // sum_I b_iI x_jI = delta_ij
    EXPECT_NEAR((bx - Mat3::Identity()).norm(), 0.0, 1e-14);
  }
}

TEST(Hex8, UniformGradientIsVolumeDerivative) {
  const Hex8Nodal x = distorted();
  const auto g = el::hex8_uniform_gradient(x);
  const Real h = 1e-6;
  for (int n = 0; n < 8; ++n)
    for (int i = 0; i < 3; ++i) {
      Hex8Nodal xp = x, xm = x;
      xp(i, n) += h;
      xm(i, n) -= h;
      const Real dv = (el::hex8_volume(xp) - el::hex8_volume(xm)) / (2 * h);
      EXPECT_NEAR(g.b(i, n) * g.volume, dv, 1e-9);
    }
}

TEST(Hex8, ExactVolumes) {
  EXPECT_NEAR(el::hex8_volume(box(1, 2, 3)), 6.0, 1e-14);
  // Square frustum: bottom 2x2 at z = 0, top 1x1 at z = 1, volume 7/3.
  Hex8Nodal f;
  f << 0, 2, 2, 0, 0.5, 1.5, 1.5, 0.5,  //
      0, 0, 2, 2, 0.5, 0.5, 1.5, 1.5,   //
      0, 0, 0, 0, 1, 1, 1, 1;
  EXPECT_NEAR(el::hex8_volume(f), 7.0 / 3.0, 1e-14);
  // Unit cube with node 7 (1,1,1) raised by d: warped top z = 1 + d x y, volume 1 + d/4.
  Hex8Nodal w = box(1, 1, 1);
  w(2, 6) += 0.3;
  EXPECT_NEAR(el::hex8_volume(w), 1.0 + 0.3 / 4.0, 1e-14);
  // Distorted element: V is homogeneous of degree 3 in the coordinates, so (Euler)
  // sum_I x_I . dV/dx_I = 3 V, i.e. V = (1/3) V sum_I b_I . x_I.
  Hex8Nodal d = distorted();
  const auto g = el::hex8_uniform_gradient(d);
  Real euler = 0;
  for (int n = 0; n < 8; ++n) euler += g.b.col(n).dot(d.col(n));
  EXPECT_NEAR(euler * g.volume / 3.0, g.volume, 1e-14);
  // An affine map of the cube: V = 8 det(A) for the bi-unit cube.
  const Mat3 a = Mat3::Identity() + 0.2 * sample_gradient();
  Hex8Nodal c;
  for (int n = 0; n < 8; ++n)
    c.col(n) = a * Vec3(el::kHexNodeXi[n][0], el::kHexNodeXi[n][1], el::kHexNodeXi[n][2]);
  EXPECT_NEAR(el::hex8_volume(c), 8.0 * a.determinant(), 1e-13);
}

TEST(Hex8, PatchTestLinearVelocityGivesExactConstantRate) {
  const Mat3 a = sample_gradient();
  for (const Hex8Nodal& x : {box(1, 2, 3), distorted()}) {
    const auto g = el::hex8_uniform_gradient(x);
    const Hex8Nodal v = linear_field(x, Vec3(1, -2, 3), a);
    Mat3 d, w;
    el::hex8_rate_and_spin(g.b, v, d, w);
    EXPECT_NEAR((d - 0.5 * (a + a.transpose())).norm(), 0.0, 1e-14);
    EXPECT_NEAR((w - 0.5 * (a - a.transpose())).norm(), 0.0, 1e-14);
    const Voigt6 dv = el::hex8_strain_rate(g.b, v);
    EXPECT_NEAR(dv[3], a(0, 1) + a(1, 0), 1e-14);  // engineering shear rate
  }
}

TEST(Hex8, RigidBodyMotionGivesZeroRateAndForce) {
  const Hex8Nodal x = distorted();
  const auto g = el::hex8_uniform_gradient(x);
  Mat3 omega;
  omega << 0, -3, 2, 3, 0, -1, -2, 1, 0;  // skew
  const Hex8Nodal v = linear_field(x, Vec3(4, 5, -6), omega);
  Mat3 d, w;
  el::hex8_rate_and_spin(g.b, v, d, w);
  EXPECT_NEAR(d.norm(), 0.0, 1e-14);
  EXPECT_NEAR((w - omega).norm(), 0.0, 1e-14);
  // Zero strain rate -> zero stress increment -> zero force from an unstressed element.
  const Hex8Nodal f = el::hex8_internal_force(g.b, g.volume, Voigt6::Zero());
  EXPECT_EQ(f.norm(), 0.0);
}

TEST(Hex8, InternalForceEquilibriumAndPower) {
  const Hex8Nodal x = distorted();
  const auto g = el::hex8_uniform_gradient(x);
  Voigt6 s;
  s << 10, -4, 3, 2, -1, 5;
  const Hex8Nodal f = el::hex8_internal_force(g.b, g.volume, s);
  EXPECT_NEAR(f.rowwise().sum().norm(), 0.0, 1e-13);  // force balance
  Vec3 m = Vec3::Zero();
  for (int n = 0; n < 8; ++n) m += x.col(n).cross(f.col(n));
  EXPECT_NEAR(m.norm(), 0.0, 1e-13);  // moment balance (symmetric stress)
  // Power: sum f . v = -V sigma : D for any nodal velocity.
  Hex8Nodal v;
  for (int n = 0; n < 8; ++n) v.col(n) = Vec3(std::sin(n + 1.0), std::cos(2.0 * n), 0.3 * n - 1);
  const Voigt6 dv = el::hex8_strain_rate(g.b, v);
  EXPECT_NEAR(f.cwiseProduct(v).sum(), -g.volume * k::stress_dot_strain(s, dv), 1e-12);
}

TEST(Hex8, PatchOfDistortedElementsConstantStressBalancesInteriorNode) {
  // 3x3x3 node grid, interior node perturbed; 8 elements share it.
  Vec3 p[3][3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int l = 0; l < 3; ++l) p[i][j][l] = Vec3(i, j, l);
  p[1][1][1] += Vec3(0.17, -0.11, 0.23);
  p[2][1][1] += Vec3(0.0, 0.1, -0.05);
  p[1][2][0] += Vec3(0.05, 0.0, 0.0);
  Voigt6 s;
  s << 3, -2, 1, 0.5, 0.7, -0.4;
  Vec3 f_center = Vec3::Zero();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int l = 0; l < 2; ++l) {
        Hex8Nodal x;
        int centre_slot = -1;
        for (int n = 0; n < 8; ++n) {
          const int a = i + (el::kHexNodeXi[n][0] > 0), b = j + (el::kHexNodeXi[n][1] > 0),
                    c = l + (el::kHexNodeXi[n][2] > 0);
          x.col(n) = p[a][b][c];
          if (a == 1 && b == 1 && c == 1) centre_slot = n;
        }
        const auto g = el::hex8_uniform_gradient(x);
        ASSERT_GT(g.volume, 0);
        f_center += el::hex8_internal_force(g.b, g.volume, s).col(centre_slot);
      }
  EXPECT_NEAR(f_center.norm(), 0.0, 1e-13);
}

TEST(Hex8, DegenerateWedgeAndTet) {
  // Wedge: triangle (0,0),(1,0),(0,1) extruded to z = 1; N3 = N4, N7 = N8.
  Hex8Nodal w;
  w << 0, 1, 0, 0, 0, 1, 0, 0,  //
      0, 0, 1, 1, 0, 0, 1, 1,   //
      0, 0, 0, 0, 1, 1, 1, 1;
  // Tet: N1, N2, N3 = N4, N5 = N6 = N7 = N8.
  Hex8Nodal t;
  t << 0, 1, 0, 0, 0, 0, 0, 0,  //
      0, 0, 1, 1, 0, 0, 0, 0,   //
      0, 0, 0, 0, 1, 1, 1, 1;
  const Mat3 a = sample_gradient();
  const Real vol[2] = {0.5, 1.0 / 6.0};
  int idx = 0;
  for (const Hex8Nodal& x : {w, t}) {
    const auto g = el::hex8_uniform_gradient(x);
    EXPECT_NEAR(g.volume, vol[idx], 1e-15);
    const Hex8Nodal v = linear_field(x, Vec3(0.1, 0.2, 0.3), a);
    const Mat3 l = el::hex8_velocity_gradient(g.b, v);
    EXPECT_NEAR((l - a).norm(), 0.0, 1e-13);
    EXPECT_NEAR(g.b.rowwise().sum().norm(), 0.0, 1e-14);
    EXPECT_GT(el::hex8_characteristic_length(x, g.volume), 0.0);
    ++idx;
  }
  // Tet altitude helper: unit right tet, smallest altitude 1/sqrt(3) (onto the slanted face).
  EXPECT_NEAR(el::tet4_min_altitude(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)),
              1.0 / std::sqrt(3.0), 1e-15);
}

TEST(Hex8, CharacteristicLength) {
  const Hex8Nodal x = box(1, 2, 3);
  EXPECT_NEAR(el::hex8_characteristic_length(x, el::hex8_volume(x)), 6.0 / 6.0, 1e-15);
  const Hex8Nodal y = box(0.5, 2, 4);
  EXPECT_NEAR(el::hex8_characteristic_length(y, el::hex8_volume(y)), 4.0 / 8.0, 1e-15);
}

TEST(Hex8, CentroidGradientEqualsUniformForParallelepiped) {
  const Mat3 a = Mat3::Identity() + 0.2 * sample_gradient();
  Hex8Nodal c;
  for (int n = 0; n < 8; ++n)
    c.col(n) = a * Vec3(el::kHexNodeXi[n][0], el::kHexNodeXi[n][1], el::kHexNodeXi[n][2]);
  EXPECT_NEAR((el::hex8_centroid_gradient(c) - el::hex8_uniform_gradient(c).b).norm(), 0.0, 1e-14);
}
