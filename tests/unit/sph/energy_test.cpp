// SPDX-License-Identifier: MIT
/// @file
/// @brief Energy conservation of SPH water with the real sound speed (Gruneisen, Hertel's
/// constants): a bath at rest over 100,000 cycles (2D; 3D shortened, the full run is Slow) and a
/// water-hammer collision of two blocks with weak artificial viscosity, where the pressure work
/// must neither create nor destroy energy.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "test_util.hpp"

using namespace pontoon;

namespace {

/// Hertel's water (thesis Table 4-1): C = 1647 m/s, S1 = 1.921, GAMMA0 = 0.35.
sph::testing::FluidSpec hertel_water() {
  sph::testing::FluidSpec f;
  f.gruneisen = true;
  f.c0 = 1647;
  f.s1 = 1.921;
  f.gamma0 = 0.35;
  return f;
}

struct Energies { Real kinetic = 0, internal = 0, potential = 0; };

/// Kinetic, internal and gravitational potential energy (potential: -m g . x) of the particles.
Energies energies(const state::ParticleSet& P, const Vec3& g) {
  Energies e;
  for (std::size_t k = 0; k < P.n; ++k) {
    e.kinetic += 0.5 * P.mass[k] * P.v[k].squaredNorm();
    e.internal += P.mass[k] * P.e[k];
    e.potential -= P.mass[k] * g.dot(P.x[k]);
  }
  return e;
}

struct BathResult { double max_density_change = 0, max_energy_drift = 0, max_kinetic = 0, energy_scale = 0; };

/// A column nx x ny (x nz) at rest under gravity with a hydrostatic start, walls all round
/// except the free surface, run for `cycles` cycles.
BathResult bath_at_rest(int dim, int nx, int ny, int nz, std::int64_t cycles) {
  const Real dx = 0.002, g = 9.81;
  auto m = sph::test::dam_break(dim, dx, nx, ny, nz, nx * dx, hertel_water(), true);
  const Vec3 gv(0, -g, 0);
  sph::testing::Driver drv(m);
  drv.initialize(gv);
  const auto& P = drv.particles();
  std::vector<Real> rho0(P.n);
  for (std::size_t k = 0; k < P.n; ++k) rho0[static_cast<std::size_t>(P.orig[k])] = P.rho[k];
  const Energies e0 = energies(P, gv);
  BathResult r;
  Real mass = 0;
  for (std::size_t k = 0; k < P.n; ++k) mass += P.mass[k];
  r.energy_scale = mass * g * ny * dx;  // m g H: the column's potential energy scale
  for (std::int64_t c = 0; c < cycles; ++c) {
    drv.step();
    if (c % 100 != 99 && c != cycles - 1) continue;
    for (std::size_t k = 0; k < P.n; ++k)
      r.max_density_change = std::max(r.max_density_change,
                                      std::abs(P.rho[k] / rho0[static_cast<std::size_t>(P.orig[k])] - 1));
    const Energies e = energies(P, gv);
    const Real drift = (e.kinetic + e.internal + e.potential) - (e0.kinetic + e0.internal + e0.potential);
    r.max_energy_drift = std::max(r.max_energy_drift, std::abs(drift));
    r.max_kinetic = std::max(r.max_kinetic, e.kinetic);
  }
  std::printf("[bath %dD, %lld cycles, t = %.4f s] max |rho/rho0 - 1| = %.2e, max |dE| = %.2e (m g H = %.2e), "
              "max KE = %.2e\n", dim, static_cast<long long>(cycles), drv.time(), r.max_density_change,
              r.max_energy_drift, r.energy_scale, r.max_kinetic);
  return r;
}

// The criterion: density within 0.1 % and energy bounded over 100,000 cycles (the Slow
// tests; the regular ones run 5,000 cycles).
TEST(SphEnergy, GruneisenBathAtRest2D) {
  const auto r = bath_at_rest(2, 8, 16, 1, 5000);
  EXPECT_LT(r.max_density_change, 1e-3);
  EXPECT_LT(r.max_energy_drift, 1e-3 * r.energy_scale);
  EXPECT_LT(r.max_kinetic, 1e-3 * r.energy_scale);
}

TEST(SphEnergy, Slow_GruneisenBathAtRest2D100kCycles) {
  const auto r = bath_at_rest(2, 8, 16, 1, 100000);
  EXPECT_LT(r.max_density_change, 1e-3);
  EXPECT_LT(r.max_energy_drift, 1e-3 * r.energy_scale);
  EXPECT_LT(r.max_kinetic, 1e-3 * r.energy_scale);
}

TEST(SphEnergy, GruneisenBathAtRest3D) {
  const auto r = bath_at_rest(3, 4, 8, 4, 5000);
  EXPECT_LT(r.max_density_change, 1e-3);
  EXPECT_LT(r.max_energy_drift, 1e-3 * r.energy_scale);
  EXPECT_LT(r.max_kinetic, 1e-3 * r.energy_scale);
}

TEST(SphEnergy, Slow_GruneisenBathAtRest3D100kCycles) {
  const auto r = bath_at_rest(3, 4, 8, 4, 100000);
  EXPECT_LT(r.max_density_change, 1e-3);
  EXPECT_LT(r.max_energy_drift, 1e-3 * r.energy_scale);
  EXPECT_LT(r.max_kinetic, 1e-3 * r.energy_scale);
}

// Two blocks of water meet head-on at 2 x 1 m/s (water hammer, p ~ rho c v = 1.6 MPa) and ring
// for thousands of cycles with weak artificial viscosity (Q1 = 0.1, Q2 = 0.003). The pressure
// work is integrated per particle with the trapezoidal rule of the EOS kernels (the left-point
// rule it replaced drifted without bound: the 2-D wedge runs lost 7 % of their energy in 15 ms
// with the default viscosity, and more than 100 % with this one). What is left is the
// time-integration error of the impulsive start, which shrinks with the step.
double water_hammer_energy_error(Real tssfac, double* stored) {
  const Real dx = 0.001;
  const int n = 12;
  model::Model m;
  m.sph_control.idim = 2;
  m.bulk_viscosity.q1 = 0.1;
  m.bulk_viscosity.q2 = 0.003;
  const Index part = sph::testing::add_fluid_part(m, 1, hertel_water());
  sph::testing::add_block(m, part, 2, dx, Vec3::Zero(), n, n, 1);
  sph::testing::add_block(m, part, 2, dx, Vec3(n * dx, 0, 0), n, n, 1);
  sph::testing::Driver drv(m, {}, tssfac);
  drv.initialize(Vec3::Zero());
  auto& P = drv.particles();
  for (std::size_t k = 0; k < P.n; ++k) P.v[k] = Vec3(P.x[k][0] < n * dx ? 1.0 : -1.0, 0, 0);
  const Energies e0 = energies(P, Vec3::Zero());
  const Real total0 = e0.kinetic + e0.internal;
  // Energy at the full step t^n: v^n = (v^{n-1/2} + v^{n+1/2}) / 2 (the loop keeps half-step
  // velocities) with e^n. The storage order changes when the lists are rebuilt, so everything is
  // kept by original index.
  auto by_orig = [&P](std::vector<Vec3>& v, std::vector<Real>& e, std::vector<Real>& mass) {
    v.resize(P.n); e.resize(P.n); mass.resize(P.n);
    for (std::size_t k = 0; k < P.n; ++k) {
      const auto o = static_cast<std::size_t>(P.orig[k]);
      v[o] = P.v[k]; e[o] = P.e[k]; mass[o] = P.mass[k];
    }
  };
  std::vector<Vec3> v_prev, v_now;
  std::vector<Real> e_prev, e_now, mass;
  by_orig(v_prev, e_prev, mass);
  double worst = 0, ie_max = 0;
  const Real t_end = 2.6e-3;
  while (drv.time() < t_end) {
    drv.step();
    by_orig(v_now, e_now, mass);
    Real ke = 0, ie = 0;
    for (std::size_t o = 0; o < P.n; ++o) {
      ke += 0.5 * mass[o] * (0.5 * (v_prev[o] + v_now[o])).squaredNorm();
      ie += mass[o] * e_prev[o];
    }
    worst = std::max(worst, std::abs((ke + ie) / total0 - 1));
    ie_max = std::max(ie_max, ie);
    v_prev = v_now;
    e_prev = e_now;
  }
  std::printf("[water hammer 2D, TSSFAC %.2f] %lld cycles to t = %.3e s: max |E/E0 - 1| = %.2e, max internal / E0 = %.3f\n",
              tssfac, static_cast<long long>(drv.cycle()), drv.time(), worst, ie_max / total0);
  *stored = ie_max / total0;
  return worst;
}

}  // namespace

TEST(SphEnergy, WaterHammerCollision2D) {
  double stored = 0, stored_half = 0;
  const double err = water_hammer_energy_error(0.9, &stored);
  const double err_half = water_hammer_energy_error(0.45, &stored_half);
  EXPECT_GT(stored, 0.2);             // the collision stores a real part of the energy
  EXPECT_LT(err, 0.04);               // measured 2.6 % at TSSFAC 0.9
  EXPECT_LT(err_half, 0.5 * err);     // first order or better in the step: measured 0.77 %
  EXPECT_LT(err_half, 0.01);
}

// glstat's external work includes the work of gravity on the particles (Simulation books what
// System::body_force_work() returns). A collapsing column (c = 10 sqrt(gH), weak viscosity):
// the booked work equals the potential energy given up, and kinetic + internal energy grow by
// it. Without it, a wedge run lost the potential energy of the water it lifted from the balance
// (30 deg M2: ratio 0.93 at 40 ms; docs/validation.md).
TEST(SphEnergy, GravityWorkBookedForParticles) {
  const Real dx = 0.004, g = 9.81;
  const int nx = 10, ny = 20;
  sph::testing::FluidSpec f;
  f.c0 = 10 * std::sqrt(g * ny * dx);
  auto m = sph::test::dam_break(2, dx, nx, ny, 1, 4 * nx * dx, f, true);
  const Vec3 gv(0, -g, 0);
  sph::testing::Driver drv(m);
  drv.initialize(gv);
  const auto& P = drv.particles();
  const Energies e0 = energies(P, gv);
  EXPECT_EQ(drv.system().body_force_work(), 0.0);
  while (drv.time() < 0.1) drv.step();
  const Energies e1 = energies(P, gv);
  const Real w = drv.system().body_force_work();
  const Real released = e0.potential - e1.potential;  // potential energy given up by the column
  const Real gained = (e1.kinetic + e1.internal) - (e0.kinetic + e0.internal);
  std::printf("[gravity work] t = %.3f s: booked %.6e, potential released %.6e (%+.2e), kinetic + internal gained "
              "%.6e (%+.2e)\n", drv.time(), w, released, w / released - 1, gained, gained / w - 1);
  Real mass = 0;
  for (std::size_t k = 0; k < P.n; ++k) mass += P.mass[k];
  EXPECT_GT(released, 0.02 * mass * g * ny * dx);  // the column has collapsed well under way
  EXPECT_NEAR(w / released, 1.0, 0.01);
  EXPECT_NEAR(gained / w, 1.0, 0.02);
}

