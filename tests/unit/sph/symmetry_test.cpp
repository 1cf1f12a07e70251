// SPDX-License-Identifier: MIT
/// @file
/// @brief Symmetry planes: a half model with a plane equals the full model to rounding.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.hpp"

using namespace pontoon;

TEST(SphSymmetry, HalfModelEqualsFullModel2D) {
  // A column of water centred on x = 0 collapsing both ways in a tank [-L, L]; the half model
  // keeps x >= 0 and a symmetry plane at x = 0 (normal +x).
  const Real dx = 0.005, L = 0.2;
  const int nhalf = 10, ny = 30;
  sph::testing::FluidSpec f;
  f.c0 = 10 * std::sqrt(9.81 * ny * dx);
  auto build = [&](bool half) {
    model::Model m;
    m.sph_control.idim = 2;
    m.sph_control.ihydro = 1;
    const Index part = sph::testing::add_fluid_part(m, 1, f);
    for (int j = 0; j < ny; ++j)
      for (int i = half ? 0 : -nhalf; i < nhalf; ++i)
        sph::testing::add_particle(m, part, Vec3((i + 0.5) * dx, (j + 0.5) * dx, 0), dx * dx);
    sph::testing::add_plane(m, Vec3::Zero(), Vec3::UnitY());
    sph::testing::add_plane(m, Vec3(L, 0, 0), -Vec3::UnitX());
    if (half) sph::testing::add_plane(m, Vec3::Zero(), Vec3::UnitX());
    else sph::testing::add_plane(m, Vec3(-L, 0, 0), Vec3::UnitX());
    return m;
  };
  const auto mh = build(true), mf = build(false);
  sph::testing::Driver dh(mh), df(mf);
  const Real dt = 1e-4;
  dh.set_fixed_dt(dt);
  df.set_fixed_dt(dt);
  dh.initialize(Vec3(0, -9.81, 0));
  df.initialize(Vec3(0, -9.81, 0));
  for (int s = 0; s < 400; ++s) { dh.step(); df.step(); }
  // Match half-model particles to the full model's x >= 0 particles by initial position.
  const auto sh = sph::test::snapshot(dh.particles()), sf = sph::test::snapshot(df.particles());
  Real max_dx = 0, max_dv = 0, max_drho = 0, vmax = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nhalf; ++i) {
      const std::size_t kh = static_cast<std::size_t>(j * nhalf + i);
      const std::size_t kf = static_cast<std::size_t>(j * 2 * nhalf + (i + nhalf));
      max_dx = std::max(max_dx, (sh.x[kh] - sf.x[kf]).norm());
      max_dv = std::max(max_dv, (sh.v[kh] - sf.v[kf]).norm());
      max_drho = std::max(max_drho, std::abs(sh.rho[kh] - sf.rho[kf]));
      vmax = std::max(vmax, sf.v[kf].norm());
    }
  std::printf("[symmetry] after 400 steps (t = %.3f s, max |v| = %.3f m/s): max |dx| = %.2e m, max |dv| = %.2e m/s, "
              "max |drho| = %.2e kg/m3\n", dh.time(), vmax, max_dx, max_dv, max_drho);
  EXPECT_GT(vmax, 0.1);
  EXPECT_LT(max_dx, 1e-9 * L);
  EXPECT_LT(max_dv, 1e-9);
  EXPECT_LT(max_drho, 1e-9 * f.rho0);
  EXPECT_EQ(dh.system().stats().wall_corrections, 0);
}
