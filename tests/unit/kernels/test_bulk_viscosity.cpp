// SPDX-License-Identifier: MIT
/// @file
/// @brief Unit tests of the bulk viscosity and its time-step limit.
#include <gtest/gtest.h>

#include <cmath>

#include "kernels/element/bulk_viscosity.hpp"

namespace el = pontoon::kernels::element;
using pontoon::Real;

TEST(BulkViscosity, CompressionOnly) {
  const Real rho = 1000, l = 0.002, c = 1647, d = -500.0;
  const Real q = el::bulk_viscosity(el::kDefaultQ1, el::kDefaultQ2, rho, l, c, d);
  EXPECT_DOUBLE_EQ(q, rho * l * (1.5 * l * d * d - 0.06 * c * d));
  EXPECT_GT(q, 0.0);
  EXPECT_EQ(el::bulk_viscosity(1.5, 0.06, rho, l, c, 500.0), 0.0);
  EXPECT_EQ(el::bulk_viscosity(1.5, 0.06, rho, l, c, 0.0), 0.0);
  EXPECT_NEAR(el::bulk_viscosity_length(8e-9), 2e-3, 1e-15);
}

TEST(BulkViscosity, StableTimeStep) {
  const Real l = 0.002, c = 1647;
  EXPECT_DOUBLE_EQ(el::stable_time_step(l, c, 1.5, 0.06, 0.0), l / c);
  EXPECT_DOUBLE_EQ(el::stable_time_step(l, c, 1.5, 0.06, 100.0), l / c);
  const Real d = -2000;
  const Real qq = 0.06 * c + 1.5 * l * 2000;
  const Real dt = el::stable_time_step(l, c, 1.5, 0.06, d);
  EXPECT_DOUBLE_EQ(dt, l / (qq + std::sqrt(qq * qq + c * c)));
  EXPECT_LT(dt, l / c);
}
