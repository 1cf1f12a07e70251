// SPDX-License-Identifier: MIT
/// @file
/// @brief The largest Mach number per part (System::mach_records, the update stage's run summary).
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <string>

#include "sph/stages.hpp"
#include "test_util.hpp"

using namespace pontoon;

namespace {

/// Two separate blocks moving uniformly, no gravity: part 1 (linear polynomial, c0 = 20) at
/// (1.5, 0.5) m/s and part 2 (Gruneisen C = 4) at (0, -0.6) m/s, 1 m apart.
model::Model two_blocks() {
  model::Model m;
  m.sph_control.idim = 2;
  sph::testing::FluidSpec a;
  a.c0 = 20;
  sph::testing::FluidSpec b;
  b.c0 = 4;
  b.gruneisen = true;
  const Index pa = sph::testing::add_fluid_part(m, 11, a);
  const Index pb = sph::testing::add_fluid_part(m, 12, b);
  sph::testing::add_block(m, pa, 2, 0.01, Vec3::Zero(), 8, 6, 1);
  sph::testing::add_block(m, pb, 2, 0.01, Vec3(1.0, 0, 0), 5, 7, 1);
  return m;
}

void set_velocities(sph::testing::Driver& drv, const model::Model& m) {
  auto& v = drv.state().nodes.v;
  v.assign(m.nodes.size(), Vec3::Zero());
  for (std::size_t k = 0; k < m.sph.size(); ++k)
    v[static_cast<std::size_t>(m.sph.node[k])] = m.sph.part[k] == 0 ? Vec3(1.5, 0.5, 0) : Vec3(0, -0.6, 0);
}

}  // namespace

TEST(SphMach, UniformBlocksReportSpeedOverReferenceSoundSpeed) {
  const auto m = two_blocks();
  sph::testing::Driver drv(m);
  set_velocities(drv, m);
  drv.initialize(Vec3::Zero());
  for (int i = 0; i < 5; ++i) drv.step();
  const auto& P = drv.particles();
  // the blocks keep their speeds (no pressure, no velocity differences)
  for (std::size_t k = 0; k < P.n; ++k)
    ASSERT_NEAR(P.v[k].norm(), P.part[k] == 0 ? std::sqrt(2.5) : 0.6, 1e-12);
  const auto& r = drv.system().mach_records();
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0].mach, std::sqrt(1.5 * 1.5 + 0.5 * 0.5) / 20, 1e-12);
  EXPECT_NEAR(r[1].mach, 0.6 / 4, 1e-12);
  EXPECT_NEAR(r[1].speed, 0.6, 1e-12);
  for (const auto& rec : r) {
    EXPECT_GE(rec.cycle, 0);
    EXPECT_LT(rec.cycle, 5);
    EXPECT_GE(rec.time, 0.0);
    EXPECT_LT(rec.time, drv.time());
  }
  // the particles named belong to their parts (block 1: NIDs 1..48, block 2: 49..83)
  EXPECT_GE(r[0].id, 1);
  EXPECT_LE(r[0].id, 48);
  EXPECT_GE(r[1].id, 49);
  EXPECT_LE(r[1].id, 83);
  // run summary: one line per part, a warning for part 12 (Mach 0.15 > 0.1) only
  const auto lines = sph::mach_summary(m, drv.system());
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_FALSE(lines[0].warning);
  EXPECT_NE(lines[0].text.find("SPH part 11: largest Mach number 7.9057e-02"), std::string::npos) << lines[0].text;
  EXPECT_FALSE(lines[1].warning);
  EXPECT_NE(lines[1].text.find("SPH part 12: largest Mach number 1.5000e-01"), std::string::npos) << lines[1].text;
  EXPECT_TRUE(lines[2].warning);
  EXPECT_NE(lines[2].text.find("density variations above 1 %"), std::string::npos) << lines[2].text;
}

TEST(SphMach, LargestMachIsTheSameForAnyThreadCount) {
  // a collapsing column: speeds differ from particle to particle
  const auto m = sph::test::dam_break(2, 0.01, 10, 20, 1, 0.4);
  sph::MachRecord ref;
  for (int threads : {1, 3}) {
    const int old = omp_get_max_threads();
    omp_set_num_threads(threads);
    sph::testing::Driver drv(m);
    drv.initialize(Vec3(0, -9.81, 0));
    while (drv.time() < 0.05) drv.step();
    omp_set_num_threads(old);
    const auto r = drv.system().mach_records()[0];
    // the record is the maximum of |v| / c0 over the run: at least the current one of every particle
    const auto& P = drv.particles();
    for (std::size_t k = 0; k < P.n_active; ++k) EXPECT_LE(P.v[k].norm() / 20, r.mach * (1 + 1e-14));
    EXPECT_GT(r.mach, 0.0);
    if (threads == 1) { ref = r; continue; }
    EXPECT_EQ(r.mach, ref.mach);
    EXPECT_EQ(r.id, ref.id);
    EXPECT_EQ(r.cycle, ref.cycle);
    EXPECT_EQ(r.time, ref.time);
  }
}
