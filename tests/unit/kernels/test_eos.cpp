// SPDX-License-Identifier: MIT
/// @file
/// @brief Unit tests of the linear-polynomial and Gruneisen EOS kernels.
#include <gtest/gtest.h>

#include <cmath>

#include "kernels/eos/gruneisen.hpp"
#include "kernels/eos/linear_polynomial.hpp"

namespace eos = pontoon::kernels::eos;
using pontoon::Real;

namespace {

constexpr Real kRho0 = 1000.0;

struct NamedSet {
  const char* name;
  eos::GruneisenParams g;
  Real p_ref[5];  // at mu = 0.001, 0.01, 0.05, 0.1, -0.01 with E = 0 (exact rational arithmetic)
};

eos::GruneisenParams make(Real c, Real s1, Real s2, Real s3, Real g0) {
  eos::GruneisenParams g;
  g.c = c;
  g.s1 = s1;
  g.s2 = s2;
  g.s3 = s3;
  g.gamma0 = g0;
  g.a = 0;
  return g;
}

// Thesis Table 4-1, rho0 = 1000 kg/m^3.
const NamedSet kSets[] = {
    {"Kuroda", make(1490, 1.79, 0, 0, 1.65),
     {2224001.0511617796, 22595449.672816418, 121375589.01979573, 266310134.7376512, -22201000}},
    {"Hertel", make(1647, 1.921, 0, 0, 0.35),
     {2719854.5674460777, 27860711.284602299, 155189020.63813439, 356237038.04379374, -27126090}},
    {"Liu", make(1480, 2.56, 1.96, 1.23, 0.5),
     {2198906.640510445, 22782301.005707845, 135070107.76896819, 345819909.68769884, -21904000}},
    {"Tabiei", make(1647, 1.92, -0.096, 0, 0.35),
     {2719848.6005608635, 27859614.370527934, 155098424.0700855, 355474915.8267417, -27126090}},
    {"Webster", make(2417, 1.41, 0, 0, 0),
     {5852528.9789526202, 59489896.022230156, 319671356.2174657, 698729004.94845498, -58418890}},
};
const Real kMu[5] = {0.001, 0.01, 0.05, 0.1, -0.01};

/// Integrate dE/dV = -p(mu(V), E) by RK4 from V = 1 to v_end (fine reference quadrature).
template <class P>
Real rk4_energy(P&& p_of, Real e0, Real v_end, int n) {
  Real v = 1.0, e = e0;
  const Real h = (v_end - 1.0) / n;
  auto f = [&](Real vv, Real ee) { return -p_of(1.0 / vv - 1.0, ee); };
  for (int i = 0; i < n; ++i) {
    const Real k1 = f(v, e);
    const Real k2 = f(v + 0.5 * h, e + 0.5 * h * k1);
    const Real k3 = f(v + 0.5 * h, e + 0.5 * h * k2);
    const Real k4 = f(v + h, e + h * k3);
    e += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    v += h;
  }
  return e;
}

}  // namespace

TEST(EosGruneisen, Table41PressureVsCompression) {
  for (const auto& s : kSets) {
    for (int i = 0; i < 5; ++i) {
      const Real p = eos::pressure(s.g, kRho0, kMu[i], 0.0);
      EXPECT_NEAR(p, s.p_ref[i], 1e-13 * std::abs(s.p_ref[i])) << s.name << " mu=" << kMu[i];
    }
  }
}

TEST(EosGruneisen, EnergyTermAndVolumeCorrection) {
  eos::GruneisenParams g = make(1647, 1.921, 0.1, 0.05, 0.35);
  g.a = 0.5;
  EXPECT_NEAR(eos::pressure(g, kRho0, 0.05, 2e5), 155250164.08478925, 1e-13 * 1.6e8);
  EXPECT_NEAR(eos::pressure(g, kRho0, -0.02, 2e5), -54184180.0, 1e-13 * 5.5e7);
  EXPECT_DOUBLE_EQ(eos::dp_de(g, 0.05), 0.35 + 0.5 * 0.05);
  // Both branches meet at mu = 0 with slope rho0 C^2.
  EXPECT_NEAR(eos::pressure(g, kRho0, 1e-9, 0), kRho0 * 1647.0 * 1647.0 * 1e-9, 1e-6);
}

TEST(EosGruneisen, DerivativeMatchesFiniteDifference) {
  for (const auto& s : kSets) {
    eos::GruneisenParams g = s.g;
    g.a = 0.3;
    for (Real mu : {0.02, 0.08, -0.03}) {
      const Real e = 1e5, h = 1e-7;
      const Real fd = (eos::pressure(g, kRho0, mu + h, e) - eos::pressure(g, kRho0, mu - h, e)) / (2 * h);
      EXPECT_NEAR(eos::dp_dmu(g, kRho0, mu, e), fd, 1e-6 * std::abs(fd)) << s.name;
    }
  }
}

TEST(EosGruneisen, SoundSpeedIsIsentropicDerivative) {
  const eos::GruneisenParams g = kSets[1].g;  // Hertel
  for (Real mu : {0.0, 0.01, 0.05, -0.01}) {
    const Real e = 2e5, dmu = 1e-8;
    // Two short isentropic steps either side of mu using the energy update (dE = -p dV).
    auto state = [&](Real m1) {
      const Real v0 = 1.0 / (1.0 + mu), v1 = 1.0 / (1.0 + m1);
      const Real p0 = eos::pressure(g, kRho0, mu, e);
      return eos::update_energy(g, kRho0, m1, e, p0, v1 - v0).p;
    };
    const Real dp = state(mu + dmu) - state(mu - dmu);
    const Real drho = kRho0 * 2 * dmu;
    const Real c2 = eos::sound_speed_sq(g, kRho0, mu, e);
    EXPECT_NEAR(c2, dp / drho, 1e-6 * c2) << "mu=" << mu;
  }
  EXPECT_NEAR(eos::sound_speed(g, kRho0, 0.0, 0.0), 1647.0, 1e-9);
}

TEST(EosLinearPolynomial, ClosedFormAndTensionConvention) {
  eos::LinearPolynomialParams q;
  q.c0 = 1e5;
  q.c1 = 2.2e9;
  q.c2 = 9.54e9;
  q.c3 = 1.45e10;
  q.c4 = 0.28;
  q.c5 = 0.28;
  q.c6 = 0.1;
  EXPECT_NEAR(eos::pressure(q, 0.02, 2.5e5), 48103410.0, 1e-13 * 4.8e7);
  // mu < 0: C2 mu^2 and C6 mu^2 are dropped.
  EXPECT_NEAR(eos::pressure(q, -0.02, 2.5e5), -43947400.0, 1e-13 * 4.4e7);
  const Real mu = -0.02, e = 2.5e5;
  EXPECT_DOUBLE_EQ(eos::pressure(q, mu, e),
                   q.c0 + q.c1 * mu + q.c3 * mu * mu * mu + (q.c4 + q.c5 * mu) * e);
  // Water as in the thesis: C1 = bulk modulus only.
  eos::LinearPolynomialParams w;
  w.c1 = 2.2e9;
  EXPECT_DOUBLE_EQ(eos::pressure(w, 0.001, 0.0), 2.2e6);
  EXPECT_NEAR(eos::sound_speed(w, kRho0, 0.0, 0.0), std::sqrt(2.2e9 / kRho0), 1e-9);
  for (Real m : {0.03, -0.03}) {
    const Real h = 1e-7;
    const Real fd = (eos::pressure(q, m + h, e) - eos::pressure(q, m - h, e)) / (2 * h);
    EXPECT_NEAR(eos::dp_dmu(q, m, e), fd, 1e-6 * std::abs(fd));
  }
}

TEST(EosLinearPolynomial, IdealGasSoundSpeed) {
  // Ideal gas: C4 = C5 = gamma - 1 gives p = (gamma - 1) rho e and c^2 = gamma p / rho.
  eos::LinearPolynomialParams q;
  q.c4 = q.c5 = 0.4;
  const Real rho0 = 1.225, mu = 0.3, e_spec = 2.5e5, e = rho0 * e_spec;
  const Real rho = rho0 * (1 + mu);
  const Real p = eos::pressure(q, mu, e);
  EXPECT_NEAR(p, 0.4 * rho * e_spec, 1e-9 * p);
  EXPECT_NEAR(eos::sound_speed_sq(q, rho0, mu, e), 1.4 * p / rho, 1e-9 * p / rho);
}

TEST(EosEnergy, ClosedFormSolvesTheImplicitTrapezoid) {
  const eos::GruneisenParams g = kSets[2].g;  // Liu (S2, S3 active)
  const Real e_n = 3e5, mu_n = 0.02, mu1 = 0.021;
  const Real dv = 1.0 / (1.0 + mu1) - 1.0 / (1.0 + mu_n);
  const Real p_n = eos::pressure(g, kRho0, mu_n, e_n);
  const Real q_n = 1e4, q1 = 2e4, de = 7.0;
  const auto r = eos::update_energy(g, kRho0, mu1, e_n, p_n, dv, q_n, q1, de);
  EXPECT_NEAR(r.p, eos::pressure(g, kRho0, mu1, r.e), 1e-9);
  EXPECT_NEAR(r.e, e_n - 0.5 * (p_n + q_n + r.p + q1) * dv + de, 1e-9);
  // Pressure floor (MAT_NULL cutoff): expansion below p_min.
  const Real dv2 = 1.0 / (1.0 - 0.01) - 1.0;
  const auto c = eos::update_energy(g, kRho0, -0.01, 0.0, 0.0, dv2, 0, 0, 0, -1e5);
  EXPECT_TRUE(c.cut);
  EXPECT_DOUBLE_EQ(c.p, -1e5);
  EXPECT_NEAR(c.e, -0.5 * (0.0 - 1e5) * dv2, 1e-12);
}

TEST(EosEnergy, UniaxialCompressionPathMatchesFineQuadrature) {
  const Real mu_end = 0.1;
  const Real v_end = 1.0 / (1.0 + mu_end);
  const int n_steps = 2000;
  auto run = [&](auto&& params, auto&& p_of, Real e0) {
    Real e = e0, v = 1.0, mu = 0.0;
    Real p = p_of(0.0, e0);
    for (int k = 1; k <= n_steps; ++k) {
      const Real v1 = 1.0 + (v_end - 1.0) * k / n_steps;
      const Real mu1 = 1.0 / v1 - 1.0;
      const auto r = eos::update_energy(params, kRho0, mu1, e, p, v1 - v);
      e = r.e;
      p = r.p;
      v = v1;
      mu = mu1;
    }
    (void)mu;
    const Real ref = rk4_energy(p_of, e0, v_end, 200000);
    return std::pair<Real, Real>(e, ref);
  };
  for (const auto& s : kSets) {
    eos::GruneisenParams g = s.g;
    for (Real a : {0.0, 0.5}) {
      g.a = a;
      for (Real e0 : {0.0, 2.5e5}) {
        auto p_of = [&](Real m, Real ee) { return eos::pressure(g, kRho0, m, ee); };
        const auto [e, ref] = run(g, p_of, e0);
        EXPECT_NEAR(e, ref, 1e-6 * std::abs(ref)) << s.name << " a=" << a << " e0=" << e0;
        EXPECT_GT(e, e0);  // compression work raises the internal energy
      }
    }
  }
  eos::LinearPolynomialParams q;
  q.c1 = 2.2e9;
  q.c2 = 9.54e9;
  q.c3 = 1.45e10;
  q.c4 = q.c5 = 0.28;
  q.c6 = 0.1;
  auto p_of = [&](Real m, Real ee) { return eos::pressure(q, m, ee); };
  const auto [e, ref] = run(q, p_of, 1e5);
  EXPECT_NEAR(e, ref, 1e-6 * std::abs(ref));
}

TEST(EosBatch, MatchesPointwise) {
  const eos::GruneisenParams g = kSets[1].g;
  Real mu[4] = {0.01, -0.01, 0.05, 0.0}, e[4] = {0, 1e5, 2e5, 3e5}, p[4];
  eos::pressure_batch(g, kRho0, 4, mu, e, p);
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(p[i], eos::pressure(g, kRho0, mu[i], e[i]));
}
