// SPDX-License-Identifier: MIT
/// @file
/// @brief Multi-resolution SPH: two parts of different h0 interacting (CONT = 0). A stacked column
/// (h0 = 0.75 mm over 2.0 mm) at rest: its residual acceleration at the hydrostatic start, the
/// settled interface pressure (2D, 3D) and thread-count determinism. docs/sph.md, "Multi-resolution
/// interface".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <omp.h>

#include "test_util.hpp"

using namespace pontoon;

namespace {

struct Stacked {
  model::Model m;
  Real g = 9.81, H = 0, Hc = 0, dxc = 0, dxf = 0, W = 0;
  sph::testing::FluidSpec f;
};

/// Coarse part (h0 = 2.0 mm) below a fine part (h0 = 0.75 mm), CONT = 0, same fluid, IHYDRO = 1,
/// walls at x = 0, x = W, y = 0 (3D: also z = 0, z = depth). `nz` coarse layers deep in 3D.
Stacked stacked(int dim, int ncx, int ncy, int ncz, int form) {
  Stacked s;
  const Real cslh = 1.2;
  s.dxc = 2.0e-3 / cslh;
  const Real dxf0 = 0.75e-3 / cslh;
  s.W = ncx * s.dxc;
  s.Hc = ncy * s.dxc;
  const Real Dz = ncz * s.dxc;
  const int nfx = static_cast<int>(std::lround(s.W / dxf0)), nfy = static_cast<int>(std::lround(s.Hc / dxf0));
  const int nfz = dim == 3 ? static_cast<int>(std::lround(Dz / dxf0)) : 1;
  s.dxf = s.W / nfx;
  s.H = s.Hc + nfy * s.dxf;
  s.m.sph_control.idim = dim;
  s.m.sph_control.ihydro = 1;
  s.m.sph_control.form = form;
  s.f.c0 = 10 * std::sqrt(s.g * s.H);
  const Index coarse = sph::testing::add_fluid_part(s.m, 1, s.f);
  const Index fine = sph::testing::add_fluid_part(s.m, 2, s.f);
  sph::testing::add_block(s.m, coarse, dim, s.dxc, Vec3::Zero(), ncx, ncy, ncz);
  sph::testing::add_block(s.m, fine, dim, s.dxf, Vec3(0, s.Hc, 0), nfx, nfy, nfz);
  sph::testing::add_plane(s.m, Vec3::Zero(), Vec3::UnitX());
  sph::testing::add_plane(s.m, Vec3(s.W, 0, 0), -Vec3::UnitX());
  sph::testing::add_plane(s.m, Vec3::Zero(), Vec3::UnitY());
  if (dim == 3) {
    sph::testing::add_plane(s.m, Vec3::Zero(), Vec3::UnitZ());
    sph::testing::add_plane(s.m, Vec3(0, 0, Dz), -Vec3::UnitZ());
  }
  return s;
}


/// Per row (y rounded to 10 nm): mean (a + g)_y / g at the hydrostatic start, i.e. after one
/// forces pass on the initial state; rows within `band` of the interface.
std::map<long, double> start_residual(const sph::Options& opt, Real band, Stacked& s) {
  sph::testing::Driver drv(s.m, opt);
  drv.initialize(Vec3(0, -s.g, 0));
  auto& P = drv.particles();
  drv.system().interact();
  std::map<long, std::pair<double, int>> acc;
  for (std::size_t i = 0; i < P.n; ++i) {
    if (std::abs(P.x[i][1] - s.Hc) > band) continue;
    auto& r = acc[std::lround(P.x[i][1] * 1e8)];
    r.first += (P.f[i][1] / P.mass[i] - s.g) / s.g;
    r.second += 1;
  }
  std::map<long, double> out;
  for (auto& [k, r] : acc) out[k] = r.first / r.second;
  return out;
}

struct AtRest {
  double coarse = 0, fine = 0;  ///< interface pressure / hydrostatic - 1, both sides
  double vmax = 0;              ///< max |v| / sqrt(g H) at the end
  double ymin_fine = 0, ymax_coarse = 0;
  double energy_drift = 0;      ///< (E_end - E_0) / (m g H), E = kinetic + internal + potential
  std::size_t n = 0;
};

/// Runs the stacked column to t_end; pressures averaged over the last quarter, over the coarse
/// particles of the top coarse row and the fine ones of the two bottom fine rows.
AtRest run_at_rest(Stacked& s, const sph::Options& opt, Real t_end) {
  sph::testing::Driver drv(s.m, opt);
  drv.initialize(Vec3(0, -s.g, 0));
  const auto& P = drv.particles();
  auto energy = [&] {
    Real e = drv.system().kinetic_energy() + drv.system().internal_energy();
    for (std::size_t k = 0; k < P.n; ++k) e += P.mass[k] * s.g * P.x[k][1];
    return e;
  };
  Real mass = 0;
  for (std::size_t k = 0; k < P.n; ++k) mass += P.mass[k];
  const Real e0 = energy();
  double pc = 0, pf = 0, pce = 0, pfe = 0;
  while (drv.time() < t_end) {
    drv.step();
    if (drv.time() < 0.75 * t_end) continue;
    for (std::size_t k = 0; k < P.n; ++k) {
      const Real y = P.x[k][1];
      const Real exact = s.f.rho0 * s.g * (s.H - y);
      if (P.part[k] == 0 && y > s.Hc - s.dxc && y < s.Hc) { pc += P.p[k]; pce += exact; }
      if (P.part[k] == 1 && y > s.Hc && y < s.Hc + 2 * s.dxf) { pf += P.p[k]; pfe += exact; }
    }
  }
  AtRest r;
  r.n = P.n;
  r.coarse = pc / pce - 1;
  r.fine = pf / pfe - 1;
  r.ymin_fine = 1e9;
  r.ymax_coarse = -1e9;
  Real vmax = 0;
  for (std::size_t k = 0; k < P.n; ++k) {
    vmax = std::max(vmax, P.v[k].norm());
    if (P.part[k] == 1) r.ymin_fine = std::min(r.ymin_fine, double(P.x[k][1]));
    else r.ymax_coarse = std::max(r.ymax_coarse, double(P.x[k][1]));
  }
  r.vmax = vmax / std::sqrt(s.g * s.H);
  r.energy_drift = (energy() - e0) / (mass * s.g * s.H);
  if (s.Hc == 0) {  // a single-part control column
    std::printf("[multi-resolution %dD control, one part] %zu particles, t = %.3f s: max |v| = %.2e sqrt(gH); energy "
                "drift %.1e m g H\n", s.m.sph_control.idim, P.n, drv.time(), r.vmax, r.energy_drift);
    return r;
  }
  std::printf("[multi-resolution %dD%s] %zu particles, t = %.3f s: interface pressure coarse side %+.2f %%, fine side "
              "%+.2f %% of rho g (H - y); max |v| = %.2e sqrt(gH); lowest fine particle %.3f mm, highest coarse %.3f mm "
              "(interface %.3f mm); energy drift %.1e m g H\n",
              s.m.sph_control.idim, opt.interface_correction ? "" : ", no interface correction", P.n, drv.time(),
              100 * r.coarse, 100 * r.fine, r.vmax, 1e3 * r.ymin_fine, 1e3 * r.ymax_coarse, 1e3 * s.Hc, r.energy_drift);
  return r;
}

void expect_at_rest(const Stacked& s, const AtRest& r) {
  EXPECT_NEAR(r.coarse, 0.0, 0.03);
  EXPECT_NEAR(r.fine, 0.0, 0.03);
  EXPECT_LT(r.vmax, 0.02);
  EXPECT_GT(r.ymin_fine, s.Hc - s.dxc);  // no leak of fine particles into the coarse layer
}

/// One part only, with the 3D stacked column's width, depth, height and walls, nx particles across:
/// the control of the 3D at-rest test (how much a column of one resolution moves in this set-up).
Stacked single3d(int nx) {
  Stacked s;
  const Real cslh = 1.2;
  s.dxc = 2.0e-3 / cslh;
  s.W = 6 * s.dxc;
  const Real Dz = 3 * s.dxc;
  const Real dx = s.W / nx;
  s.dxf = dx;
  const int ny = static_cast<int>(std::lround(2 * 12 * s.dxc / dx));
  const int nz = static_cast<int>(std::lround(Dz / dx));
  s.H = ny * dx;
  s.Hc = 0;
  s.m.sph_control.idim = 3;
  s.m.sph_control.ihydro = 1;
  s.m.sph_control.form = 1;
  s.f.c0 = 10 * std::sqrt(s.g * s.H);
  const Index part = sph::testing::add_fluid_part(s.m, 1, s.f);
  sph::testing::add_block(s.m, part, 3, dx, Vec3::Zero(), nx, ny, nz);
  sph::testing::add_plane(s.m, Vec3::Zero(), Vec3::UnitX());
  sph::testing::add_plane(s.m, Vec3(s.W, 0, 0), -Vec3::UnitX());
  sph::testing::add_plane(s.m, Vec3::Zero(), Vec3::UnitY());
  sph::testing::add_plane(s.m, Vec3::Zero(), Vec3::UnitZ());
  sph::testing::add_plane(s.m, Vec3(0, 0, Dz), -Vec3::UnitZ());
  return s;
}

}  // namespace

// The cause of the interface error, measured at the hydrostatic start: with the plain sum form the
// fine rows next to the coarse part carry a residual (a + g) of up to ~15 g, the zeroth-order term
// (2 p_i / rho_i) sum_j V_j grad W_ij of kernels of two widths truncated at the interface. With
// the interface gradient G_ij every row is within the single-resolution FORM 1 error (~2 % g).
TEST(SphMultiResolution, ResidualAtHydrostaticStart2D) {
  sph::Options plain;
  plain.interface_correction = false;
  auto s0 = stacked(2, 12, 12, 1, 1);
  double worst_plain = 0;
  for (const auto& [k, v] : start_residual(plain, 8e-3, s0)) worst_plain = std::max(worst_plain, std::abs(v));
  auto s1 = stacked(2, 12, 12, 1, 1);
  double worst = 0;
  long worst_row = 0;
  for (const auto& [k, v] : start_residual(sph::Options{}, 8e-3, s1))
    if (std::abs(v) > worst) { worst = std::abs(v); worst_row = k; }
  std::printf("[multi-resolution] start residual |a + g| / g within 8 mm of the interface: plain sum form %.2f, "
              "with the interface gradient %.4f (row y = %.3f mm)\n", worst_plain, worst, worst_row * 1e-5);
  EXPECT_GT(worst_plain, 1.0);
  EXPECT_LT(worst, 0.03);
}

// Coarse part below a fine part, at rest: the column stays at rest across the interface and the
// pressure is continuous through it (within 3 % of rho g (H - y) on both sides).
TEST(SphMultiResolution, StackedPartsAtRest2D) {
  auto s = stacked(2, 12, 12, 1, 1);
  sph::testing::Driver probe(s.m);
  probe.initialize(Vec3(0, -s.g, 0));
  EXPECT_NEAR(probe.system().parts()[0].h0, 2.0e-3, 1e-9);
  EXPECT_NEAR(probe.system().parts()[1].h0, 1.2 * s.dxf, 1e-9);
  const auto r = run_at_rest(s, sph::Options{}, 0.15);
  expect_at_rest(s, r);
  EXPECT_LT(std::abs(r.energy_drift), 1e-4);
}

// 3D: 6 x 12 x 3 coarse below 16 x 32 x 8 fine (4,312 particles). The pressure criterion is the
// 2D one. The speed criterion is relative: in this thin 3D column (3 coarse layers deep) a single
// fine part alone moves at 4.3e-2 sqrt(gH) after 0.15 s (the coarse part alone 1.0e-3), so the
// test asks that the interface add no motion beyond the fine part's own: max |v| of the stacked
// column at most that of the fine-only column of the same size (measured 2.7e-2 against 4.3e-2).
// About a minute of CPU: slow suite. docs/sph.md, "Multi-resolution interface".
TEST(SphMultiResolution, Slow_StackedPartsAtRest3D) {
  auto s = stacked(3, 6, 12, 3, 1);
  const auto r = run_at_rest(s, sph::Options{}, 0.15);
  EXPECT_NEAR(r.coarse, 0.0, 0.03);
  EXPECT_NEAR(r.fine, 0.0, 0.03);
  EXPECT_GT(r.ymin_fine, s.Hc - s.dxc);
  EXPECT_LT(std::abs(r.energy_drift), 1e-4);
  auto fine_only = single3d(16);
  const auto c = run_at_rest(fine_only, sph::Options{}, 0.15);
  EXPECT_LE(r.vmax, c.vmax);
}

namespace {

/// Two 2-D blocks, CONT = 0: 12 x 12 coarse particles (h0 = 2.0 mm, CSLH 1.2) at the origin and
/// a fine block (h0 = 0.75 mm) of the same size `gap` to its right; c0 = 20 U (U = 1 m/s).
model::Model colliding_blocks(Real gap, Real ddelta = 0) {
  const Real cslh = 1.2, U = 1.0;
  const Real dxc = 2.0e-3 / cslh, dxf = 0.75e-3 / cslh;
  const int nc = 12, nf = static_cast<int>(std::lround(nc * dxc / dxf));
  const Real L = nc * dxc;
  model::Model m;
  m.sph_control.idim = 2;
  m.sph_control.ddelta = ddelta;
  sph::testing::FluidSpec f;
  f.c0 = 20 * U;
  const Index coarse = sph::testing::add_fluid_part(m, 1, f);
  const Index fine = sph::testing::add_fluid_part(m, 2, f);
  sph::testing::add_block(m, coarse, 2, dxc, Vec3::Zero(), nc, nc, 1);
  sph::testing::add_block(m, fine, 2, dxf, Vec3(L + gap, 0, 0), nf, nf, 1);
  return m;
}

}  // namespace

// Particles entering and leaving the band: a coarse block (h0 = 2.0 mm) and a fine block
// (h0 = 0.75 mm) start apart (no band) and collide at +-U, 2D, no walls, no gravity, c = 20 U.
// The band forms between two free surfaces as they meet and changes every step. Before the set
// dropped particles with a truncated support or a weak tie to the band (and bounded |a| h), a_i
// = (...) / S_i went to 1e2-1e6 / h where S_i ~ 1e-7 and the run blew up at 1.3 ms (speeds of
// 1e10 m/s). Now: momentum conserved to rounding (G_ij antisymmetric whatever the band is),
// kinetic + internal energy at full steps within 1.3 % (the plain sum form: 1.2 %, the
// time-integration error of the impulsive collision), no particle faster than 5 U (corner
// particles are thrown off at 3.45 U, 3.2 U with the plain sum form).
TEST(SphMultiResolution, CollidingBlocksBandForms2D) {
  const Real U = 1.0;
  const model::Model m = colliding_blocks(5e-3);
  sph::testing::Driver drv(m);
  drv.initialize(Vec3::Zero());
  auto& P = drv.particles();
  for (std::size_t k = 0; k < P.n; ++k) P.v[k] = Vec3(P.part[k] == 0 ? U : -U, 0, 0);
  auto totals = [&P](Vec3& mom, Real& ke, Real& ie) {
    mom.setZero(); ke = 0; ie = 0;
    for (std::size_t k = 0; k < P.n; ++k) {
      mom += P.mass[k] * P.v[k];
      ke += 0.5 * P.mass[k] * P.v[k].squaredNorm();
      ie += P.mass[k] * P.e[k];
    }
  };
  Vec3 mom0;
  Real ke0, ie0;
  totals(mom0, ke0, ie0);
  Real pscale = 0;
  for (std::size_t k = 0; k < P.n; ++k) pscale += P.mass[k] * U;
  // energy at full steps: KE of (v^{n-1/2} + v^{n+1/2}) / 2 with e^n, by original index
  std::vector<Vec3> v_prev(P.n), v_now(P.n);
  std::vector<Real> e_prev(P.n), e_now(P.n), mass(P.n);
  auto by_orig = [&P, &mass](std::vector<Vec3>& v, std::vector<Real>& e) {
    for (std::size_t k = 0; k < P.n; ++k) {
      const auto o = static_cast<std::size_t>(P.orig[k]);
      v[o] = P.v[k]; e[o] = P.e[k]; mass[o] = P.mass[k];
    }
  };
  by_orig(v_prev, e_prev);
  double worst_e = 0, worst_p = 0, vmax = 0;
  std::size_t near_max = 0;
  while (drv.time() < 8e-3 && drv.cycle() < 5000) {  // about 270 cycles
    drv.step();
    by_orig(v_now, e_now);
    Real ke = 0, ie = 0;
    for (std::size_t o = 0; o < P.n; ++o) {
      ke += 0.5 * mass[o] * (0.5 * (v_prev[o] + v_now[o])).squaredNorm();
      ie += mass[o] * e_prev[o];
    }
    worst_e = std::max(worst_e, std::abs((ke + ie) / (ke0 + ie0) - 1));
    v_prev = v_now;
    e_prev = e_now;
    Vec3 mom;
    Real k1, i1;
    totals(mom, k1, i1);
    worst_p = std::max(worst_p, (mom - mom0).norm() / pscale);
    // fine particles less than 4 mm ahead of the coarse block's front: the blocks are in contact
    Real xc = -1e9;
    for (std::size_t k = 0; k < P.n; ++k) {
      vmax = std::max(vmax, double(P.v[k].norm()));
      if (P.part[k] == 0) xc = std::max(xc, P.x[k][0]);
    }
    std::size_t near = 0;
    for (std::size_t k = 0; k < P.n; ++k)
      if (P.part[k] == 1 && P.x[k][0] < xc + 4e-3) ++near;
    near_max = std::max(near_max, near);
  }
  std::printf("[multi-resolution collision 2D] %zu particles, t = %.2e s: max |dP| / (sum m U) = %.1e, max |E/E0 - 1| "
              "= %.2e, max speed %.2f U, up to %zu fine particles less than 4 mm ahead of the coarse front\n", P.n, drv.time(),
              worst_p, worst_e, vmax / U, near_max);
  EXPECT_GE(drv.time(), 8e-3);
  EXPECT_LT(worst_p, 1e-12);
  EXPECT_LT(worst_e, 0.03);
  EXPECT_LT(vmax, 5 * U);  // corner particles thrown off by the impact: 3.45 U (plain sum form 3.2 U)
  EXPECT_GT(near_max, 100u);  // the blocks met
}

TEST(SphMultiResolution, OneVsTwoThreadsBitIdentical) {
  auto run = [](int threads) {
    auto s = stacked(2, 12, 12, 1, 1);
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    sph::testing::Driver drv(s.m);
    drv.initialize(Vec3(0, -s.g, 0));
    for (int k = 0; k < 150; ++k) drv.step();
    omp_set_num_threads(saved);
    return sph::test::snapshot(drv.particles());
  };
  EXPECT_TRUE(sph::test::identical(run(1), run(2)));
}

// The AVX-512 loops with the band passes after them (band_force_rows, band_density_rows over the
// band pairs of interface_solve) against the scalar loops with the band terms inside the pair
// loop: two blocks of different h0 colliding at 2 U (a moving band, so the band terms of the
// density rate and the forces act), with and without density diffusion. The sums run in other
// orders and the vector loops fuse some products, so the two agree to round-off only; the bound
// 1e-9 is round-off growth room, as in SphPairLoops.SimdMatchesScalar2D.
TEST(SphMultiResolution, SimdMatchesScalarCollidingBlocks2D) {
  if (!sph::test::simd_available()) GTEST_SKIP() << "no AVX-512F on this CPU (or PONTOON_SPH_SIMD=0)";
  const Real U = 1.0, dxf = 0.75e-3 / 1.2;
  for (const Real ddelta : {0.0, 0.1}) {
    const model::Model m = colliding_blocks(1e-3, ddelta);
    auto run = [&](bool simd) {
      sph::Options opt;
      opt.simd = simd;
      sph::testing::Driver drv(m, opt);
      drv.initialize(Vec3::Zero());
      auto& P = drv.particles();
      for (std::size_t k = 0; k < P.n; ++k) P.v[k] = Vec3(P.part[k] == 0 ? U : -U, 0, 0);
      for (int c = 0; c < 150; ++c) drv.step();
      return sph::test::snapshot(P);
    };
    const auto a = run(true), b = run(false);
    Real dx = 0, dv = 0, drho = 0, de = 0, vmin = U;
    for (std::size_t k = 0; k < a.x.size(); ++k) {
      vmin = std::min(vmin, std::abs(a.v[k][0]));
      dx = std::max(dx, (a.x[k] - b.x[k]).norm() / dxf);
      dv = std::max(dv, (a.v[k] - b.v[k]).norm() / U);
      drho = std::max(drho, std::abs(a.rho[k] / b.rho[k] - 1));
      de = std::max(de, std::abs(a.e[k] - b.e[k]) / (U * U));
    }
    std::printf("[multi-resolution simd vs scalar, DDELTA %.1f, 150 cycles] slowest |v_x| %.2f U; max |dx|/dx %.2e, "
                "|dv|/U %.2e, |drho|/rho %.2e, |de|/U^2 %.2e\n", ddelta, vmin / U, dx, dv, drho, de);
    EXPECT_LT(vmin, 0.5 * U);  // the blocks met and slowed each other: the band terms acted
    EXPECT_LT(dx, 1e-9);
    EXPECT_LT(dv, 1e-9);
    EXPECT_LT(drho, 1e-9);
    EXPECT_LT(de, 1e-9);
  }
}

// The same column with the plain sum form (Options::interface_correction = false), for the record
// in docs/sph.md: it does not stay hydrostatic at the interface. Run with
// --gtest_also_run_disabled_tests.
TEST(SphMultiResolution, DISABLED_StackedPartsAtRestNoCorrection2D) {
  auto s = stacked(2, 12, 12, 1, 1);
  sph::Options plain;
  plain.interface_correction = false;
  const auto r = run_at_rest(s, plain, 0.15);
  EXPECT_GT(std::max(std::abs(r.coarse), std::abs(r.fine)), 0.03);
}
