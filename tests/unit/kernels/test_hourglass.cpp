// SPDX-License-Identifier: MIT
/// @file
/// @brief Unit tests of the Flanagan-Belytschko hourglass control.
#include <gtest/gtest.h>

#include <cmath>

#include "hex_fixtures.hpp"
#include "kernels/element/hourglass.hpp"

namespace el = pontoon::kernels::element;
using el::Hex8Nodal;
using pontoon::Mat3;
using pontoon::Real;
using pontoon::Vec3;
using namespace pontoon::test;

namespace {
constexpr Real kRho = 7850, kC = 5000, kQm = 0.1, kDt = 1e-7;
}

TEST(Hourglass, ShapeVectorsOrthogonalToLinearFields) {
  const Hex8Nodal x = distorted();
  const auto g = el::hex8_uniform_gradient(x);
  const el::HourglassVectors gam = el::hourglass_shape_vectors(x, g.b);
  for (int a = 0; a < 4; ++a) {
    EXPECT_NEAR(gam.row(a).sum(), 0.0, 1e-14);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(gam.row(a).dot(x.row(i)), 0.0, 1e-14);
  }
  // Base vectors: orthogonal to each other and to constants, Gamma . Gamma = 8.
  const el::HourglassVectors base = el::hourglass_base_vectors();
  const Eigen::Matrix4d gg = base * base.transpose();
  EXPECT_NEAR((gg - 8.0 * Eigen::Matrix4d::Identity()).norm(), 0.0, 0.0);
}

TEST(Hourglass, ZeroForLinearVelocityFields) {
  const Hex8Nodal x = distorted();
  const auto g = el::hex8_uniform_gradient(x);
  const Hex8Nodal v = linear_field(x, Vec3(1, 2, -3), sample_gradient());
  for (int ihq : {2, 3, 4, 5}) {
    el::HourglassStress q = el::HourglassStress::Zero();
    el::HourglassResult r;
    ASSERT_TRUE(el::hourglass_force(ihq, kQm, kRho, kC, g.volume, kDt, x, g.b, v, q, r));
    const Real scale = kRho * kC * kC * std::cbrt(g.volume) * kDt + kRho * kC * g.volume;
    EXPECT_NEAR(r.force.norm(), 0.0, 1e-13 * scale) << ihq;
    EXPECT_NEAR(r.energy, 0.0, 1e-13 * scale) << ihq;
  }
  // IHQ 1 (base vectors) is exact on parallelepipeds only.
  const Hex8Nodal b = box(1, 2, 0.5);
  const auto gb = el::hex8_uniform_gradient(b);
  const Hex8Nodal vb = linear_field(b, Vec3(1, 2, -3), sample_gradient());
  const auto r1 = el::hourglass_viscous(1, kQm, kRho, kC, gb.volume, kDt, b, gb.b, vb);
  const Real ah = el::hourglass_viscous_coefficient(kQm, kRho, kC, gb.volume);
  EXPECT_NEAR(r1.force.norm(), 0.0, 1e-14 * ah * vb.norm());
}

TEST(Hourglass, ForcesOrthogonalToLinearFieldsAndDissipative) {
  const Hex8Nodal x = distorted();
  const auto g = el::hex8_uniform_gradient(x);
  Hex8Nodal v;  // generic velocity with hourglass content
  for (int n = 0; n < 8; ++n) v.col(n) = Vec3(std::sin(1.3 * n), std::cos(0.7 * n), 0.2 * n * n - 1);
  for (int ihq : {1, 2, 3}) {
    el::HourglassStress q = el::HourglassStress::Zero();
    el::HourglassResult r;
    ASSERT_TRUE(el::hourglass_force(ihq, kQm, kRho, kC, g.volume, kDt, x, g.b, v, q, r));
    EXPECT_GT(r.force.norm(), 0.0);
    EXPECT_NEAR(r.force.rowwise().sum().norm(), 0.0, 1e-12 * r.force.norm());
    EXPECT_GT(r.energy, 0.0);
    EXPECT_NEAR(-r.force.cwiseProduct(v).sum() * kDt, r.energy, 1e-12 * r.energy);
    if (ihq >= 2) {
      // Work of the hourglass forces on any linear field vanishes (no moment either).
      const Hex8Nodal lin = linear_field(x, Vec3(0.3, -0.2, 0.1), sample_gradient());
      EXPECT_NEAR(r.force.cwiseProduct(lin).sum(), 0.0, 1e-12 * r.force.norm());
      Vec3 m = Vec3::Zero();
      for (int n = 0; n < 8; ++n) m += x.col(n).cross(r.force.col(n));
      EXPECT_NEAR(m.norm(), 0.0, 1e-12 * r.force.norm());
    }
  }
}

TEST(Hourglass, ViscousCoefficientAndModeResponse) {
  const Hex8Nodal x = box(2, 2, 2);
  const auto g = el::hex8_uniform_gradient(x);
  const el::HourglassVectors base = el::hourglass_base_vectors();
  Hex8Nodal v = Hex8Nodal::Zero();
  v.row(0) = 0.01 * base.row(0);  // x velocity in the xi*eta mode
  const auto r = el::hourglass_viscous(1, kQm, kRho, kC, g.volume, kDt, x, g.b, v);
  const Real ah = 0.25 * kQm * kRho * kC * std::cbrt(64.0);
  // qdot = 0.01 * 8, f = -ah * qdot * Gamma.
  for (int n = 0; n < 8; ++n) EXPECT_NEAR(r.force(0, n), -ah * 0.08 * base(0, n), 1e-9);
  EXPECT_NEAR(r.force.row(1).norm() + r.force.row(2).norm(), 0.0, 1e-12);
  // On a cube gamma = Gamma, so IHQ 2 equals IHQ 1.
  const auto r2 = el::hourglass_viscous(2, kQm, kRho, kC, g.volume, kDt, x, g.b, v);
  EXPECT_NEAR((r2.force - r.force).norm(), 0.0, 1e-9);
}

TEST(Hourglass, StiffnessFormStoresRecoverableEnergy) {
  const Hex8Nodal x = distorted();
  const auto g = el::hex8_uniform_gradient(x);
  const el::HourglassVectors gam = el::hourglass_shape_vectors(x, g.b);
  Hex8Nodal v = Hex8Nodal::Zero();
  v.row(2) = 0.05 * el::hourglass_base_vectors().row(3);
  el::HourglassStress q = el::HourglassStress::Zero();
  const Real kk = el::hourglass_stiffness_coefficient(kQm, kRho, kC, g.volume, g.b);
  Real e = 0;
  const int n = 50;
  for (int s = 0; s < n; ++s) e += el::hourglass_stiffness(kQm, kRho, kC, g.volume, kDt, x, g.b, v, q).energy;
  // Linear spring: stored energy = |Q|^2 / (2k); Q = k qdot t.
  EXPECT_NEAR(e, q.squaredNorm() / (2 * kk), 1e-12 * e);
  const el::HourglassStress qdot = v * gam.transpose();
  EXPECT_NEAR((q - kk * n * kDt * qdot).norm(), 0.0, 1e-12 * q.norm());
  // Unloading returns the energy.
  for (int s = 0; s < n; ++s) e += el::hourglass_stiffness(kQm, kRho, kC, g.volume, kDt, x, g.b, -v, q).energy;
  EXPECT_NEAR(e, 0.0, 1e-12 * kk * (kDt * n) * (kDt * n) * qdot.squaredNorm());
  EXPECT_NEAR(q.norm(), 0.0, 1e-9);
  // Cube scaling: k = QM rho c^2 h / 4.
  const Hex8Nodal c = box(0.3, 0.3, 0.3);
  const auto gc = el::hex8_uniform_gradient(c);
  EXPECT_NEAR(el::hourglass_stiffness_coefficient(kQm, kRho, kC, gc.volume, gc.b),
              kQm * kRho * kC * kC * 0.3 / 4, 1e-6);
}

TEST(Hourglass, UnsupportedTypeReported) {
  const Hex8Nodal x = box(1, 1, 1);
  const auto g = el::hex8_uniform_gradient(x);
  el::HourglassStress q = el::HourglassStress::Zero();
  el::HourglassResult r;
  EXPECT_FALSE(el::hourglass_force(6, kQm, kRho, kC, g.volume, kDt, x, g.b, x, q, r));
  EXPECT_EQ(r.force.norm(), 0.0);
  EXPECT_TRUE(el::hourglass_force(0, kQm, kRho, kC, g.volume, kDt, x, g.b, x, q, r));
}
