// SPDX-License-Identifier: MIT
/// @file
/// @brief The closed-form hexahedron volume derivative equals the quadrature uniform gradient.
#include <Eigen/Dense>
#include <random>

#include <gtest/gtest.h>

#include "kernels/element/hex8.hpp"
#include "kernels/element/hex8_volume_derivative.hpp"

namespace pontoon {
namespace {

namespace ke = kernels::element;

TEST(Hex8Gradient, ClosedFormMatchesQuadratureOnDistortedElements) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<Real> d(-0.2, 0.2);
  for (int trial = 0; trial < 200; ++trial) {
    ke::Hex8Nodal x;
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < 3; ++i) x(i, a) = (ke::kHexNodeXi[a][i] + 1) * (0.5 + 0.3 * i) + d(rng);
    const auto ref = ke::hex8_uniform_gradient(x);
    const auto fast = ke::hex8_uniform_gradient_fast(x);
    ASSERT_GT(ref.volume, 0);
    EXPECT_NEAR(fast.volume, ref.volume, 1e-13 * ref.volume);
    EXPECT_LT((fast.b - ref.b).cwiseAbs().maxCoeff(), 1e-12 * ref.b.cwiseAbs().maxCoeff()) << "trial " << trial;
  }
}

TEST(Hex8Gradient, DegenerateWedgeAndTet) {
  ke::Hex8Nodal x;
  for (int a = 0; a < 8; ++a)
    for (int i = 0; i < 3; ++i) x(i, a) = (ke::kHexNodeXi[a][i] + 1) * 0.5;
  x.col(5) = x.col(4);  // wedge: N5 = N6
  x.col(7) = x.col(6);  //        N7 = N8
  const auto ref = ke::hex8_uniform_gradient(x);
  const auto fast = ke::hex8_uniform_gradient_fast(x);
  EXPECT_NEAR(fast.volume, ref.volume, 1e-14);
  EXPECT_LT((fast.b - ref.b).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace pontoon
