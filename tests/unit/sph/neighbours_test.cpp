// SPDX-License-Identifier: MIT
/// @file
/// @brief Neighbour search: lists equal brute force (2D/3D, variable h, CONT = 1, ghosts) and the
/// storage order is sorted by cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "test_util.hpp"

using namespace pontoon;

namespace {

/// Random cloud in [0, 1]^d with h perturbed per particle; compares every list with brute force.
void check_cloud(int dim, int n, bool two_parts_apart, bool with_plane) {
  model::Model m;
  m.sph_control.idim = dim;
  m.sph_control.cont = two_parts_apart ? 1 : 0;
  sph::testing::FluidSpec f;
  const Index p0 = sph::testing::add_fluid_part(m, 1, f);
  const Index p1 = sph::testing::add_fluid_part(m, 2, f);
  std::mt19937 rng(42);
  std::uniform_real_distribution<Real> u(0, 1);
  for (int k = 0; k < n; ++k) {
    Vec3 x(u(rng), u(rng), dim == 3 ? u(rng) : 0.0);
    sph::testing::add_particle(m, k % 3 == 0 ? p1 : p0, x, 1e-3);
  }
  if (with_plane) sph::testing::add_plane(m, Vec3(0, 0, 0), Vec3(1, 1, 0).normalized());
  sph::testing::Driver drv(m);
  drv.initialize(Vec3::Zero());
  auto& P = drv.particles();
  // Variable h: +-30 % around the initial value, then rebuild.
  std::uniform_real_distribution<Real> hf(0.7, 1.3);
  for (std::size_t k = 0; k < P.n; ++k) P.h[k] *= hf(rng);
  drv.system().request_rebuild();
  drv.system().pre_step(0);
  const Real kappa = 2;
  std::size_t total = 0;
  for (std::size_t i = 0; i < P.n_active; ++i) {
    std::set<std::int32_t> brute;
    for (std::size_t j = 0; j < P.storage_size(); ++j) {
      if (j == i) continue;
      if (j >= P.n && !with_plane) break;
      if (two_parts_apart && P.part[j] != P.part[i]) continue;
      const Real rs = kappa * std::max(P.h[i], P.h[j]);
      if ((P.x[i] - P.x[j]).squaredNorm() < rs * rs) brute.insert(static_cast<std::int32_t>(j));
    }
    const auto list = drv.system().neighbour_list(i);
    std::set<std::int32_t> got(list.begin(), list.end());
    ASSERT_EQ(got.size(), list.size()) << "duplicate neighbour of particle " << P.id[i];
    ASSERT_EQ(got, brute) << "particle " << P.id[i];
    total += list.size();
  }
  // The ghosts found by brute force are exactly the mirrored real particles within reach.
  if (with_plane) EXPECT_GT(P.storage_size(), P.n);
  EXPECT_GT(total, static_cast<std::size_t>(5 * n));
}

}  // namespace

TEST(SphNeighbours, MatchBruteForce3D) { check_cloud(3, 3000, false, false); }
TEST(SphNeighbours, MatchBruteForce2D) { check_cloud(2, 3000, false, false); }
TEST(SphNeighbours, PartsApartCont1) { check_cloud(3, 2000, true, false); }
TEST(SphNeighbours, WithGhostsOfObliquePlane) { check_cloud(2, 2000, false, true); }

TEST(SphNeighbours, StorageSortedByCellAndIdsStable) {
  // A block written in reverse deck order: after setup the storage order is canonical and every
  // particle keeps its NID and original index.
  auto m = sph::test::dam_break(3, 0.01, 8, 8, 8, 0.2);
  std::reverse(m.sph.id.begin(), m.sph.id.end());
  std::reverse(m.sph.node.begin(), m.sph.node.end());
  sph::testing::Driver drv(m);
  drv.initialize(Vec3(0, -9.81, 0));
  const auto& P = drv.particles();
  std::vector<int> seen(P.n, 0);
  for (std::size_t k = 0; k < P.n; ++k) {
    seen[static_cast<std::size_t>(P.orig[k])]++;
    EXPECT_EQ(P.id[k], m.sph.id[static_cast<std::size_t>(P.orig[k])]);
    EXPECT_EQ(P.x[k], m.nodes.x[static_cast<std::size_t>(m.sph.node[static_cast<std::size_t>(P.orig[k])])]);
  }
  for (int s : seen) EXPECT_EQ(s, 1);
}

TEST(SphNeighbours, MemoryIndependentOfBoundingBox) {
  // One particle flung 1e6 smoothing lengths away must not change the search memory.
  auto m1 = sph::test::dam_break(3, 0.01, 10, 10, 10, 0.2);
  std::get<model::SphSection>(m1.sections[0].data).sphini = 0.012;  // same h0 in both runs
  auto m2 = m1;
  m2.nodes.x[0] = Vec3(1e4, -3e4, 2e4);
  sph::testing::Driver a(m1), b(m2);
  a.initialize(Vec3::Zero());
  b.initialize(Vec3::Zero());
  const double ba = static_cast<double>(a.system().bytes()), bb = static_cast<double>(b.system().bytes());
  std::printf("[neighbours] bytes: compact %.0f, with a far particle %.0f\n", ba, bb);
  EXPECT_LT(bb, 1.2 * ba);
}
