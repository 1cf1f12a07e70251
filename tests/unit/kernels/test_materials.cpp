// SPDX-License-Identifier: MIT
/// @file
/// @brief Unit tests of the elastic, null, plastic-kinematic and piecewise-linear kernels.
#include <gtest/gtest.h>

#include <cmath>

#include "kernels/material/elastic.hpp"
#include "kernels/material/null.hpp"
#include "kernels/material/piecewise_linear.hpp"
#include "kernels/material/plastic_kinematic.hpp"

namespace mat = pontoon::kernels::material;
namespace k = pontoon::kernels;
using pontoon::Real;
using pontoon::Voigt6;

namespace {

constexpr Real kE = 200e9, kNu = 0.3, kSy = 250e6, kEt = 2e9;
constexpr Real kTol = 4e-15;  // relative, a few ulps

Voigt6 v6(Real a, Real b, Real c, Real d, Real e, Real f) {
  Voigt6 v;
  v << a, b, c, d, e, f;
  return v;
}

/// Total strain increment producing the uniaxial stress increment ds along x with plastic
/// strain increment dp (plastic flow along the uniaxial direction).
Voigt6 uniaxial_strain(Real ds, Real dp) {
  return v6(ds / kE + dp, -kNu * ds / kE - 0.5 * dp, -kNu * ds / kE - 0.5 * dp, 0, 0, 0);
}

mat::PlasticKinematicParams mat003(Real beta) {
  mat::PlasticKinematicParams m;
  m.ro = 7850;
  m.e = kE;
  m.pr = kNu;
  m.sigy = kSy;
  m.etan = kEt;
  m.beta = beta;
  return m;
}

mat::PiecewiseLinearParams mat024() {
  mat::PiecewiseLinearParams m;
  m.ro = 7850;
  m.e = kE;
  m.pr = kNu;
  m.sigy = kSy;
  m.etan = kEt;
  return m;
}

}  // namespace

TEST(Elastic, UniaxialStrain) {
  mat::ElasticParams m{7850, kE, kNu};
  Voigt6 s = Voigt6::Zero();
  const Real eps = 1e-3;
  mat::elastic_update(m, v6(eps, 0, 0, 0, 0, 0), s);
  const Real f = kE / ((1 + kNu) * (1 - 2 * kNu));
  EXPECT_NEAR(s[0], f * (1 - kNu) * eps, kTol * s[0]);
  EXPECT_NEAR(s[1], f * kNu * eps, kTol * s[0]);
  EXPECT_NEAR(s[2], f * kNu * eps, kTol * s[0]);
  EXPECT_EQ(s[3], 0.0);
  EXPECT_EQ(s[4], 0.0);
  EXPECT_EQ(s[5], 0.0);
}

TEST(Elastic, UniaxialStress) {
  mat::ElasticParams m{7850, kE, kNu};
  Voigt6 s = Voigt6::Zero();
  const Real eps = 1e-3;
  for (int i = 0; i < 10; ++i) mat::elastic_update(m, v6(eps / 10, -kNu * eps / 10, -kNu * eps / 10, 0, 0, 0), s);
  EXPECT_NEAR(s[0], kE * eps, 1e-14 * kE * eps);
  EXPECT_NEAR(s[1], 0.0, 1e-14 * kE * eps);
  EXPECT_NEAR(s[2], 0.0, 1e-14 * kE * eps);
}

TEST(Elastic, SimpleShear) {
  mat::ElasticParams m{7850, kE, kNu};
  const Real g = kE / (2 * (1 + kNu)), gamma = 2e-3;
  for (int c = 3; c < 6; ++c) {
    Voigt6 s = Voigt6::Zero(), d = Voigt6::Zero();
    d[c] = gamma;  // engineering shear strain
    mat::elastic_update(m, d, s);
    for (int i = 0; i < 6; ++i) {
      if (i == c) EXPECT_NEAR(s[i], g * gamma, kTol * g * gamma);
      else EXPECT_EQ(s[i], 0.0);
    }
  }
  EXPECT_NEAR(mat::elastic_wave_speed(m),
              std::sqrt(kE * (1 - kNu) / ((1 + kNu) * (1 - 2 * kNu) * 7850)), 1e-9);
}

TEST(Null, PressureCutoffAndViscousStress) {
  mat::NullParams m;
  m.ro = 1000;
  m.pc = -1e4;
  m.mu = 1e-3;
  EXPECT_EQ(mat::null_pressure(m, -5e4), -1e4);  // tension limited to PC
  EXPECT_EQ(mat::null_pressure(m, 3e5), 3e5);
  mat::NullParams m0 = m;
  m0.pc = 0;  // PC = 0: no tension
  EXPECT_EQ(mat::null_pressure(m0, -1.0), 0.0);
  // Pure shear rate gamma_dot_xy = 2 D_xy: s_xy = MU gamma_dot.
  const Voigt6 d = v6(0.1, -0.05, 0.02, 4.0, 0, -2.0);
  const Voigt6 s = mat::null_stress(m, 1e5, d);
  EXPECT_NEAR(k::voigt_trace(s), -3e5, 1e-9);
  EXPECT_DOUBLE_EQ(s[3], m.mu * 4.0);
  EXPECT_DOUBLE_EQ(s[5], m.mu * -2.0);
  EXPECT_NEAR(s[0], -1e5 + 2 * m.mu * (0.1 - 0.07 / 3), 1e-10);
  EXPECT_GT(mat::null_viscous_power(m, d), 0.0);
  m.terod = 1.5;
  m.cerod = 0.5;
  EXPECT_TRUE(mat::null_eroded(m, 1.6));
  EXPECT_TRUE(mat::null_eroded(m, 0.4));
  EXPECT_FALSE(mat::null_eroded(m, 1.0));
}

TEST(PlasticKinematic, YieldPointAndHardeningSlope) {
  for (Real beta : {0.0, 0.5, 1.0}) {
    const auto m = mat003(beta);
    Voigt6 s = Voigt6::Zero(), a = Voigt6::Zero();
    Real ep = 0;
    // Exactly to the yield point: elastic.
    auto r = mat::plastic_kinematic_update(m, uniaxial_strain(kSy, 0), 0, 0, s, a, ep);
    EXPECT_FALSE(r.yielded);
    EXPECT_NEAR(s[0], kSy, kTol * kSy);
    // Hardening: stress increment ds needs plastic strain ds / Ep.
    const Real hp = kE * kEt / (kE - kEt);
    const Real ds = 50e6;
    r = mat::plastic_kinematic_update(m, uniaxial_strain(ds, ds / hp), 0, 0, s, a, ep);
    EXPECT_TRUE(r.yielded);
    EXPECT_NEAR(s[0], kSy + ds, kTol * kSy) << beta;
    EXPECT_NEAR(s[1], 0.0, kTol * kSy);
    EXPECT_NEAR(s[2], 0.0, kTol * kSy);
    EXPECT_NEAR(ep, ds / hp, 1e-14 * ds / hp);
    // Total-strain slope of the hardening branch equals ETAN.
    const Real de_total = ds / kE + ds / hp;
    EXPECT_NEAR(ds / de_total, kEt, 1e-12 * kEt);
  }
}

TEST(PlasticKinematic, CrossingYieldInOneStep) {
  const auto m = mat003(1.0);
  Voigt6 s = Voigt6::Zero(), a = Voigt6::Zero();
  Real ep = 0;
  const Real hp = kE * kEt / (kE - kEt);
  const Real smax = kSy + 80e6;
  mat::plastic_kinematic_update(m, uniaxial_strain(smax, (smax - kSy) / hp), 0, 0, s, a, ep);
  EXPECT_NEAR(s[0], smax, kTol * smax);
  EXPECT_NEAR(ep, (smax - kSy) / hp, 1e-14 * ep);
}

TEST(PlasticKinematic, BauschingerEffect) {
  const Real hp = kE * kEt / (kE - kEt);
  const Real smax = kSy + 100e6;
  for (Real beta : {0.0, 1.0}) {
    const auto m = mat003(beta);
    Voigt6 s = Voigt6::Zero(), a = Voigt6::Zero();
    Real ep = 0;
    mat::plastic_kinematic_update(m, uniaxial_strain(smax, (smax - kSy) / hp), 0, 0, s, a, ep);
    // Reverse yield: kinematic at smax - 2 SIGY, isotropic at -smax.
    const Real reverse = beta == 0.0 ? smax - 2 * kSy : -smax;
    auto r = mat::plastic_kinematic_update(m, uniaxial_strain(reverse - smax, 0), 0, 0, s, a, ep);
    EXPECT_FALSE(r.yielded);
    EXPECT_NEAR(s[0], reverse, 1e-14 * smax);
    r = mat::plastic_kinematic_update(m, uniaxial_strain(-1e6, -1e6 / hp), 0, 0, s, a, ep);
    EXPECT_TRUE(r.yielded);
    EXPECT_NEAR(s[0], reverse - 1e6, 1e-13 * smax) << beta;
  }
}

TEST(PlasticKinematic, CowperSymondsAndFailure) {
  auto m = mat003(1.0);
  m.src = 40.4;
  m.srp = 5.0;
  m.fs = 0.01;
  const Real rate = 100.0;
  const Real kf = 1.0 + std::pow(rate / 40.4, 0.2);
  EXPECT_DOUBLE_EQ(mat::cowper_symonds_factor(m.src, m.srp, rate), kf);
  EXPECT_NEAR(mat::plastic_kinematic_yield(m, 0.0, rate), kf * kSy, 1e-6);
  Voigt6 s = Voigt6::Zero(), a = Voigt6::Zero();
  Real ep = 0;
  auto r = mat::plastic_kinematic_update(m, uniaxial_strain(kf * kSy * 0.999, 0), rate, 0, s, a, ep);
  EXPECT_FALSE(r.yielded);  // below the rate-enhanced yield
  const Real hp = kE * kEt / (kE - kEt);
  const Real ds = kf * kSy * 0.001 + 10e6;
  r = mat::plastic_kinematic_update(m, uniaxial_strain(ds, 10e6 / (kf * hp)), rate, 0, s, a, ep);
  EXPECT_TRUE(r.yielded);
  EXPECT_NEAR(s[0], kf * (kSy + hp * ep), 1e-13 * kSy);
  EXPECT_FALSE(r.failed);
  r = mat::plastic_kinematic_update(m, uniaxial_strain(0, 0.02), rate, 0, s, a, ep);
  EXPECT_TRUE(r.failed);
}

TEST(PlasticKinematic, ViscoplasticConsistency) {
  auto m = mat003(1.0);
  m.src = 40.4;
  m.srp = 5.0;
  m.vp = 1;
  const Real dt = 1e-6;
  Voigt6 s = Voigt6::Zero(), a = Voigt6::Zero();
  Real ep = 0;
  const auto r = mat::plastic_kinematic_update(m, uniaxial_strain(kSy * 1.5, 2e-4), 0, dt, s, a, ep);
  ASSERT_TRUE(r.yielded);
  const Real hp = kE * kEt / (kE - kEt);
  const Real q = k::von_mises(s);
  const Real expect = (1 + std::pow(r.deps_p / (dt * m.src), 1 / m.srp)) * (kSy + hp * ep);
  EXPECT_NEAR(q, expect, 1e-9 * kSy);
}

TEST(PiecewiseLinear, BilinearMatchesEtan) {
  const auto m = mat024();
  const mat::HardeningCurve none{};
  Voigt6 s = Voigt6::Zero();
  Real ep = 0;
  auto r = mat::piecewise_linear_update(m, none, uniaxial_strain(kSy, 0), 0, 0, s, ep);
  EXPECT_FALSE(r.yielded);
  const Real hp = kE * kEt / (kE - kEt);
  r = mat::piecewise_linear_update(m, none, uniaxial_strain(40e6, 40e6 / hp), 0, 0, s, ep);
  EXPECT_TRUE(r.yielded);
  EXPECT_NEAR(s[0], kSy + 40e6, kTol * kSy);
  EXPECT_NEAR(s[1], 0.0, kTol * kSy);
  EXPECT_NEAR(ep, 40e6 / hp, 1e-14 * ep);
}

TEST(PiecewiseLinear, CurveSegmentsWalkedExactly) {
  auto m = mat024();
  m.n_points = 4;
  const Real e[4] = {0.0, 0.01, 0.05, 0.2};
  const Real y[4] = {250e6, 300e6, 340e6, 400e6};
  for (int i = 0; i < 4; ++i) {
    m.eps[i] = e[i];
    m.es[i] = y[i];
  }
  const auto curve = mat::hardening_curve(m);
  EXPECT_DOUBLE_EQ(mat::piecewise_yield(m, curve, 0.03), 320e6);
  EXPECT_DOUBLE_EQ(mat::piecewise_yield(m, curve, 0.3), 400e6 + 0.1 * 400e6);  // last slope
  Voigt6 s = Voigt6::Zero();
  Real ep = 0;
  // One step from zero to epsp = 0.08 (third segment), crossing two breakpoints.
  const Real ep_target = 0.08;
  const Real s_target = 340e6 + (ep_target - 0.05) * (60e6 / 0.15);
  auto r = mat::piecewise_linear_update(m, curve, uniaxial_strain(s_target, ep_target), 0, 0, s, ep);
  EXPECT_TRUE(r.yielded);
  EXPECT_NEAR(ep, ep_target, 1e-14);
  // Round-off is relative to the trial stress of the single large step.
  EXPECT_NEAR(s[0], s_target, 1e-15 * r.q_trial);
  // Same path in small steps gives the same state.
  Voigt6 s2 = Voigt6::Zero();
  Real ep2 = 0;
  mat::piecewise_linear_update(m, curve, uniaxial_strain(250e6, 0), 0, 0, s2, ep2);
  const int n = 37;
  for (int i = 1; i <= n; ++i) {
    const Real ep_i = ep_target * i / n, ep_prev = ep_target * (i - 1) / n;
    const Real s_i = mat::piecewise_yield(m, curve, ep_i), s_prev = mat::piecewise_yield(m, curve, ep_prev);
    mat::piecewise_linear_update(m, curve, uniaxial_strain(s_i - s_prev, ep_i - ep_prev), 0, 0, s2, ep2);
  }
  EXPECT_NEAR(ep2, ep_target, 1e-13);
  EXPECT_NEAR(s2[0], s_target, 1e-13 * s_target);
}

TEST(PiecewiseLinear, RateScalingAndFailure) {
  auto m = mat024();
  m.c = 40.4;
  m.p = 5;
  m.fail = 0.05;
  const mat::HardeningCurve none{};
  const Real rate = 500;
  const Real kf = mat::cowper_symonds_factor(m.c, m.p, rate);
  Voigt6 s = Voigt6::Zero();
  Real ep = 0;
  const Real hp = kE * kEt / (kE - kEt);
  auto r = mat::piecewise_linear_update(m, none, uniaxial_strain(kf * kSy + 5e6, 5e6 / (kf * hp)), rate, 0, s, ep);
  EXPECT_TRUE(r.yielded);
  EXPECT_NEAR(s[0], kf * kSy + 5e6, 1e-13 * kSy);
  EXPECT_FALSE(r.failed);
  // LCSR-style external scale overrides C/P.
  Voigt6 s3 = Voigt6::Zero();
  Real ep3 = 0;
  r = mat::piecewise_linear_update(m, none, uniaxial_strain(1.2 * kSy, 0), rate, 0, s3, ep3, 1.25);
  EXPECT_FALSE(r.yielded);
  r = mat::piecewise_linear_update(m, none, uniaxial_strain(0, 0.06), rate, 0, s, ep);
  EXPECT_TRUE(r.failed);
}

TEST(PiecewiseLinear, ViscoplasticConsistency) {
  auto m = mat024();
  m.c = 40.4;
  m.p = 5;
  m.vp = 1;
  m.n_points = 3;
  const Real e[3] = {0.0, 0.001, 0.1}, y[3] = {250e6, 260e6, 400e6};
  for (int i = 0; i < 3; ++i) {
    m.eps[i] = e[i];
    m.es[i] = y[i];
  }
  const auto curve = mat::hardening_curve(m);
  const Real dt = 1e-6;
  Voigt6 s = Voigt6::Zero();
  Real ep = 0;
  const auto r = mat::piecewise_linear_update(m, curve, uniaxial_strain(400e6, 3e-3), 0, dt, s, ep);
  ASSERT_TRUE(r.yielded);
  const Real q = k::von_mises(s);
  const Real expect = (1 + std::pow(r.deps_p / (dt * m.c), 1 / m.p)) * mat::piecewise_yield(m, curve, ep);
  EXPECT_NEAR(q, expect, 1e-9 * kSy);
}
