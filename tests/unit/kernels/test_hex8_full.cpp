// SPDX-License-Identifier: MIT
/// @file
/// @brief Unit tests of the ELFORM 2 selectively reduced hexahedron operators.
#include <gtest/gtest.h>

#include <cmath>

#include "hex_fixtures.hpp"
#include "kernels/element/hex8_full.hpp"
#include "kernels/element/hourglass.hpp"

namespace el = pontoon::kernels::element;
namespace k = pontoon::kernels;
using el::Hex8Nodal;
using pontoon::Mat3;
using pontoon::Real;
using pontoon::Vec3;
using pontoon::Voigt6;
using namespace pontoon::test;

TEST(Hex8Full, ReproducesLinearFields) {
  const Mat3 a = sample_gradient();
  for (const Hex8Nodal& x : {box(1, 2, 3), distorted()}) {
    const auto op = el::hex8_full_operator(x);
    ASSERT_TRUE(op.valid);
    EXPECT_NEAR(op.volume, el::hex8_volume(x), 1e-14);
    EXPECT_NEAR((op.bbar - el::hex8_uniform_gradient(x).b).norm(), 0.0, 1e-13);
    const Hex8Nodal v = linear_field(x, Vec3(1, -1, 2), a);
    for (int g = 0; g < 8; ++g) {
      EXPECT_NEAR((el::hex8_full_rate(op, g, v) - 0.5 * (a + a.transpose())).norm(), 0.0, 1e-13);
      EXPECT_NEAR((el::hex8_full_spin(op, g, v) - 0.5 * (a - a.transpose())).norm(), 0.0, 1e-13);
      EXPECT_NEAR(op.grad[g].rowwise().sum().norm(), 0.0, 1e-13);
    }
  }
}

TEST(Hex8Full, UniformStressGivesOnePointForce) {
  const Hex8Nodal x = distorted();
  const auto op = el::hex8_full_operator(x);
  const auto g1 = el::hex8_uniform_gradient(x);
  Voigt6 s;
  s << 5, -3, 2, 1, -0.5, 0.25;
  Voigt6 sg[8];
  for (auto& v : sg) v = s;
  const Hex8Nodal f = el::hex8_full_internal_force(op, sg);
  EXPECT_NEAR((f - el::hex8_internal_force(g1.b, g1.volume, s)).norm(), 0.0, 1e-13);
}

TEST(Hex8Full, ForceIsTransposeOfRateOperator) {
  const Hex8Nodal x = distorted();
  const auto op = el::hex8_full_operator(x);
  Voigt6 sg[8];
  for (int g = 0; g < 8; ++g) sg[g] << g + 1.0, -g * 0.5, 2.0, 0.1 * g, -0.3, g * g * 0.05;
  Hex8Nodal v;
  for (int n = 0; n < 8; ++n) v.col(n) = Vec3(std::sin(n + 0.3), std::cos(1.7 * n), 0.1 * n);
  const Hex8Nodal f = el::hex8_full_internal_force(op, sg);
  Real power = 0;
  for (int g = 0; g < 8; ++g)
    power += op.weight[g] * k::stress_dot_strain(sg[g], k::strain_to_voigt(el::hex8_full_rate(op, g, v)));
  EXPECT_NEAR(f.cwiseProduct(v).sum(), -power, 1e-12);
}

TEST(Hex8Full, HourglassModesAreStrained) {
  const Hex8Nodal x = box(1, 1, 1);
  const auto op = el::hex8_full_operator(x);
  Hex8Nodal v = Hex8Nodal::Zero();
  v.row(0) = el::hourglass_base_vectors().row(0);
  Real sum = 0;
  for (int g = 0; g < 8; ++g) sum += el::hex8_full_rate(op, g, v).norm();
  EXPECT_GT(sum, 1.0);  // no zero-energy mode at the Gauss points
}
