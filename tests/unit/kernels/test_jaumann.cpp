// SPDX-License-Identifier: MIT
/// @file
/// @brief Unit tests of the Jaumann stress-rotation helpers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernels/material/jaumann.hpp"

namespace mat = pontoon::kernels::material;
namespace k = pontoon::kernels;
using pontoon::Mat3;
using pontoon::Real;
using pontoon::Voigt6;

namespace {

struct Invariants {
  Real i1, i2, i3;
};
Invariants invariants(const Voigt6& v) {
  const Mat3 s = k::voigt_to_stress(v);
  return {s.trace(), 0.5 * (s.trace() * s.trace() - (s * s).trace()), s.determinant()};
}

Mat3 spin_from_omega(Real wx, Real wy, Real wz) {
  Mat3 w;
  w << 0, -wz, wy, wz, 0, -wx, -wy, wx, 0;
  return w;
}

Voigt6 prestress() {
  Voigt6 s;
  s << 120e6, -40e6, 15e6, 33e6, -21e6, 7e6;
  return s;
}

}  // namespace

TEST(Jaumann, RotationPreservesInvariants) {
  const Voigt6 s0 = prestress();
  const Invariants a = invariants(s0);
  const Mat3 w = spin_from_omega(300.0, -120.0, 800.0);  // rad/s
  const Real dt = 1e-5;
  Voigt6 s = s0, se = s0;
  for (int i = 0; i < 1000; ++i) {
    s = mat::jaumann_rotate(s, w, dt);
    se = mat::jaumann_rotate_exact(se, w, dt);
  }
  for (const Voigt6& r : {s, se}) {
    const Invariants b = invariants(r);
    EXPECT_NEAR(b.i1, a.i1, 1e-12 * std::abs(a.i1) + 1e-12 * 120e6);
    EXPECT_NEAR(b.i2, a.i2, 1e-12 * std::abs(a.i2));
    EXPECT_NEAR(b.i3, a.i3, 1e-12 * std::abs(a.i3));
  }
  EXPECT_GT((s - s0).norm(), 1e6);  // it actually rotated
}

TEST(Jaumann, NinetyDegreesAboutZSwapsAxes) {
  Voigt6 s;
  s << 100, 20, 5, 7, 0, 0;
  const Real omega = 0.5 * std::numbers::pi;  // 90 deg in 1 s
  const Mat3 w = spin_from_omega(0, 0, omega);
  const int n = 250;
  Voigt6 r = s;
  for (int i = 0; i < n; ++i) r = mat::jaumann_rotate_exact(r, w, 1.0 / n);
  // R = rot_z(90): sigma'_xx = sigma_yy, sigma'_yy = sigma_xx, sigma'_xy = -sigma_xy.
  EXPECT_NEAR(r[0], 20, 1e-12);
  EXPECT_NEAR(r[1], 100, 1e-12);
  EXPECT_NEAR(r[2], 5, 1e-12);
  EXPECT_NEAR(r[3], -7, 1e-12);
  // Hughes-Winget: exactly orthogonal rotation.
  const Mat3 hw = mat::hughes_winget_rotation(w, 0.01);
  EXPECT_NEAR((hw * hw.transpose() - Mat3::Identity()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(hw.determinant(), 1.0, 1e-15);
}

TEST(Jaumann, FirstOrderFormAgreesToSecondOrder) {
  const Voigt6 s0 = prestress();
  const Mat3 w = spin_from_omega(10, 20, -30);
  const Real dt = 1e-6;
  const Voigt6 a = mat::jaumann_rotate_first_order(s0, w, dt);
  const Voigt6 b = mat::jaumann_rotate_exact(s0, w, dt);
  EXPECT_LT((a - b).norm(), 1e-8 * s0.norm());
  // Sign convention: d(sigma)/dt = W sigma - sigma W.
  const Mat3 s = k::voigt_to_stress(s0);
  const Voigt6 rate = k::stress_to_voigt(w * s - s * w);
  EXPECT_LT(((a - s0) / dt - rate).norm(), 1e-6 * rate.norm());
  EXPECT_LT(((b - s0) / dt - rate).norm(), 1e-3 * rate.norm());
}
