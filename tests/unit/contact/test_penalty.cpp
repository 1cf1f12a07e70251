// SPDX-License-Identifier: MIT
/// @file
/// @brief Pointwise contact laws: stiffness formulas, closest point, friction return mapping.
#include <gtest/gtest.h>

#include "kernels/contact/penalty.hpp"

namespace kc = pontoon::kernels::contact;
using pontoon::Real;
using pontoon::Vec3;

TEST(ContactKernels, StiffnessFormulas) {
  const Real K = kc::bulk_modulus(2.0e11, 0.3);
  EXPECT_NEAR(K, 2.0e11 / (3 * 0.4), 1e-3);
  EXPECT_DOUBLE_EQ(kc::penalty_solid(0.1, K, 4.0, 8.0), 0.1 * K * 16.0 / 8.0);
  EXPECT_DOUBLE_EQ(kc::penalty_shell(0.1, K, 4.0, 2.0 * std::sqrt(2.0)), 0.1 * K * 4.0 / (2.0 * std::sqrt(2.0)));
  EXPECT_DOUBLE_EQ(kc::soft_constraint(0.1, 2e-6, 1e-6), 0.5 * 0.1 * 2e-6 / 1e-12);
  EXPECT_DOUBLE_EQ(kc::segment_based(0.1, 1.0, 3.0, 0.5), 0.5 * 0.1 * 0.75 / 0.25);
  EXPECT_DOUBLE_EQ(kc::segment_based(0.1, 1.0, 0.0, 0.5), 0.5 * 0.1 * 1.0 / 0.25);  // rigid side
  EXPECT_DOUBLE_EQ(kc::spring_dt(4.0, 1.0), 4.0);
}

TEST(ContactKernels, ClosestPointRegions) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  auto in = kc::closest_point_triangle(Vec3(0.25, 0.25, 2), a, b, c);
  EXPECT_NEAR((in.q - Vec3(0.25, 0.25, 0)).norm(), 0, 1e-15);
  EXPECT_GT(in.w[0], 0); EXPECT_GT(in.w[1], 0); EXPECT_GT(in.w[2], 0);
  auto edge = kc::closest_point_triangle(Vec3(0.5, -1, 0.3), a, b, c);
  EXPECT_EQ(edge.w[2], 0.0);  // on edge ab
  EXPECT_NEAR((edge.q - Vec3(0.5, 0, 0)).norm(), 0, 1e-15);
  auto vert = kc::closest_point_triangle(Vec3(2, -1, 0), a, b, c);
  EXPECT_EQ(vert.w[1], 1.0);
  EXPECT_EQ(vert.w[0], 0.0);
  EXPECT_EQ(vert.w[2], 0.0);
}

TEST(ContactKernels, CoulombReturnStaysOnCone) {
  const Vec3 trial(3, 4, 0);  // |trial| = 5
  auto stick = kc::coulomb_return(trial, 6, 10);
  EXPECT_FALSE(stick.slipping);
  EXPECT_EQ(stick.f, trial);
  auto slip = kc::coulomb_return(trial, 2, 10);
  EXPECT_TRUE(slip.slipping);
  EXPECT_NEAR(slip.f.norm(), 2, 1e-14);
  EXPECT_NEAR(slip.f.normalized().dot(trial.normalized()), 1, 1e-14);
  EXPECT_NEAR(slip.dissipated, 2 * 3 / 10.0, 1e-14);
  EXPECT_DOUBLE_EQ(kc::friction_coefficient(0.5, 0.3, 0.0, 7), 0.5);
  EXPECT_NEAR(kc::friction_coefficient(0.5, 0.3, 1.0, 1e6), 0.3, 1e-12);
}
