// SPDX-License-Identifier: MIT
/// @file
/// @brief Structural surface-to-surface and single-surface contact: the exclusion of a node's own
/// and neighbouring segments, the SOFT = 0 stiffness (smaller of node and segment), action =
/// reaction on both sides, and bit-identical forces for one and two threads on the parallel paths.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "contact/surface_to_surface.hpp"
#include "kernels/contact/penalty.hpp"
#include "model/model.hpp"
#include "state/state.hpp"

namespace pc = pontoon::contact;
namespace pm = pontoon::model;
namespace ps = pontoon::state;
namespace kc = pontoon::kernels::contact;
using pontoon::Index;
using pontoon::Real;
using pontoon::Vec3;

namespace {

constexpr Real kThick = 0.002;

Index add_node(pm::Model& m, const Vec3& x) {
  m.nodes.id.push_back(static_cast<pontoon::Id>(m.nodes.id.size() + 1));
  m.nodes.x.push_back(x);
  m.nodes.tc.push_back(0);
  m.nodes.rc.push_back(0);
  return static_cast<Index>(m.nodes.id.size() - 1);
}

/// nx x ny shells of size h at height z in part `part`, origin (x0, y0).
void add_grid(pm::Model& m, Index part, int nx, int ny, Real h, Real x0, Real y0, Real z) {
  const Index base = static_cast<Index>(m.nodes.size());
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) add_node(m, Vec3(x0 + h * i, y0 + h * j, z));
  auto id = [&](int i, int j) { return base + j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      m.shells.id.push_back(static_cast<pontoon::Id>(m.shells.id.size() + 1));
      m.shells.part.push_back(part);
      m.shells.nodes.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      m.shells.thickness.push_back({0, 0, 0, 0});
      m.shells.beta.push_back(0);
    }
}

/// One shell of part 0 folded along its diagonal a-c (a fold hinge in z = 0 along x = y):
/// corners (0, 0, 0), (h, 0, h), (h, h, 0), (0, h, h).
void add_fold(pm::Model& m, Real h) {
  const Index a = add_node(m, Vec3(0, 0, 0)), b = add_node(m, Vec3(h, 0, h)), c = add_node(m, Vec3(h, h, 0)),
              d = add_node(m, Vec3(0, h, h));
  m.shells.id.push_back(static_cast<pontoon::Id>(m.shells.id.size() + 1));
  m.shells.part.push_back(0);
  m.shells.nodes.push_back({a, b, c, d});
  m.shells.thickness.push_back({0, 0, 0, 0});
  m.shells.beta.push_back(0);
}

/// Two shell parts (elastic, Young's moduli e1 and e2, thickness kThick) and one contact.
pm::Model base_model(pm::ContactKind kind, Real e1, Real e2) {
  pm::Model m;
  pm::Section sec;
  pm::ShellSection ss;
  ss.t = {kThick, kThick, kThick, kThick};
  sec.id = 1;
  sec.data = ss;
  m.sections = {sec};
  for (int k = 0; k < 2; ++k) {
    pm::Material mat;
    mat.id = k + 1;
    mat.kind = pm::MaterialKind::Elastic;
    mat.density = 7800;
    pontoon::kernels::material::ElasticParams ep;
    ep.ro = 7800;
    ep.e = k == 0 ? e1 : e2;
    ep.pr = 0.3;
    mat.params = ep;
    m.materials.push_back(mat);
    pm::Part p;
    p.id = k + 1;
    p.section = 0;
    p.material = k;
    p.element_kind = 2;
    m.parts.push_back(p);
    m.part_index.insert(k + 1, k);
  }
  pm::Contact c;
  c.id = 3;
  c.kind = kind;
  c.sstyp = pm::SetType::Part;
  c.ssid = 0;
  c.mstyp = pm::SetType::Part;
  c.msid = 1;
  m.contacts = {c};
  return m;
}

struct Scene {
  pm::Model m;
  ps::State s;
  std::vector<std::unique_ptr<ps::Stage>> stages;
  pc::SurfaceToSurfaceStage* stage = nullptr;
  Real t = 0;
};

std::unique_ptr<Scene> make_scene(pm::Model model, Real node_mass) {
  auto sc = std::make_unique<Scene>();
  sc->m = std::move(model);
  auto& n = sc->s.nodes;
  const std::size_t nn = sc->m.nodes.size();
  n.x0 = sc->m.nodes.x;
  n.x = sc->m.nodes.x;
  n.v.assign(nn, Vec3::Zero());
  n.a.assign(nn, Vec3::Zero());
  n.f.assign(nn, Vec3::Zero());
  n.mass.assign(nn, node_mass);
  n.flags.assign(nn, 0);
  pc::SurfaceContactFactory fac;
  EXPECT_TRUE(fac.needed_by(sc->m));
  sc->stages = fac.create(sc->m, sc->s);
  EXPECT_EQ(sc->stages.size(), 1u);
  sc->stage = dynamic_cast<pc::SurfaceToSurfaceStage*>(sc->stages.at(0).get());
  ps::StepContext ctx;
  ctx.state = &sc->s;
  sc->stage->initialize(ctx);
  return sc;
}

void step(Scene& sc, Real dt) {
  auto& n = sc.s.nodes;
  for (auto& f : n.f) f.setZero();
  ps::StepContext ctx;
  ctx.time = sc.t;
  ctx.dt = ctx.dt_prev = ctx.dt_velocity = dt;
  ctx.state = &sc.s;
  sc.stage->run(ctx);
  for (std::size_t i = 0; i < n.size(); ++i) {
    n.v[i] += n.f[i] / n.mass[i] * dt;
    n.x[i] += n.v[i] * dt;
  }
  sc.t += dt;
}

/// One contact step with the second part's four nodes (4..7, a 1 x 1 grid) moved to height z
/// and every other node back where it started, all at rest: the force on node 4.
Vec3 force_on_grid_at(Scene& sc, const std::vector<Vec3>& x0, Real z) {
  sc.s.nodes.x = x0;
  for (Index i = 4; i < 8; ++i) sc.s.nodes.x[i][2] = z;
  for (auto& v : sc.s.nodes.v) v.setZero();
  step(sc, 1e-9);
  return sc.s.nodes.f[4];
}

}  // namespace

TEST(SurfaceToSurface, SingleSurfaceExcludesOwnAndNeighbourSegments) {
  // a strip of 6 shells along x; the node between shells 2 and 3 (x = 3h, y = 0)
  auto m = base_model(pm::ContactKind::AutomaticSingleSurface, 2e11, 2e11);
  add_grid(m, 0, 6, 1, 0.01, 0, 0, 0);
  auto sc = make_scene(std::move(m), 1e-3);
  const auto& st = *sc->stage;
  ASSERT_EQ(st.a_segments(), 6u);
  ASSERT_EQ(st.entries(), 14u);  // single surface: every node of A once
  const Index j = 3;  // entries are the nodes in ascending order: node 3 is (3h, 0)
  EXPECT_TRUE(st.excluded(j, 2));   // own segments (shells 3 and 4 in 1-based IDs)
  EXPECT_TRUE(st.excluded(j, 3));
  EXPECT_TRUE(st.excluded(j, 1));   // neighbours' segments (share a node with the own ones)
  EXPECT_TRUE(st.excluded(j, 4));
  EXPECT_FALSE(st.excluded(j, 0));  // two segments away
  EXPECT_FALSE(st.excluded(j, 5));
  EXPECT_DOUBLE_EQ(st.node_offset(j), 0.5 * kThick);
}

TEST(SurfaceToSurface, StiffnessIsTheSmallerOfNodeAndSegment) {
  // A: E = 2e11 (stiff), B: E = 7e10; shells 0.01 x 0.01: k = 0.1 K A / diagonal
  auto m = base_model(pm::ContactKind::AutomaticSurfaceToSurface, 2e11, 7e10);
  add_grid(m, 0, 2, 2, 0.01, 0, 0, 0);
  add_grid(m, 1, 2, 2, 0.01, 0.003, 0.003, 0.0019);
  auto sc = make_scene(std::move(m), 1e-3);
  const auto& st = *sc->stage;
  ASSERT_EQ(st.a_segments(), 4u);
  ASSERT_EQ(st.segments().size(), 8u);
  ASSERT_EQ(st.entries(), 18u);  // 9 nodes of A against B, 9 of B against A
  const Real a = 1e-4, d = std::sqrt(2.0) * 0.01;
  const Real k_soft = kc::penalty_shell(0.1, kc::bulk_modulus(7e10, 0.3), a, d);
  const Real k_stiff = kc::penalty_shell(0.1, kc::bulk_modulus(2e11, 0.3), a, d);
  EXPECT_NEAR(st.segments()[0].k0, k_stiff, 1e-9 * k_stiff);
  EXPECT_NEAR(st.segments()[4].k0, k_soft, 1e-9 * k_soft);
  // a node of A (stiff) against a segment of B (soft) and a node of B against A: both soft
  EXPECT_NEAR(st.stiffness(0, 4, 1e-6), k_soft, 1e-9 * k_soft);
  EXPECT_NEAR(st.stiffness(9, 0, 1e-6), k_soft, 1e-9 * k_soft);
  // overlapping by 0.1 mm of the 2 mm contact thickness: both ways push, forces balance
  step(*sc, 1e-7);
  EXPECT_GT(st.stats().in_contact, 0u);
  const auto& r = st.summary();
  EXPECT_LT(r.slave_force[2], 0);  // A (below) pushed down
  EXPECT_NEAR((r.slave_force + r.master_force).norm(), 0, 1e-9 * r.slave_force.norm());
  Vec3 sum = Vec3::Zero();
  for (const auto& f : sc->s.nodes.f) sum += f;
  EXPECT_NEAR(sum.norm(), 0, 1e-9 * r.slave_force.norm());
  EXPECT_GT(st.sliding_energy(), 0);
}

// A shell folded along its diagonal a-c (a fold hinge): a node below the hinge, 1.5 contact
// thicknesses from the surface (the closest point on the hinge) but within the reach of the
// triangles' plane (|sd| = dist / sqrt(3)), does not touch (docs/contact.md, "Structural contact").
TEST(SurfaceToSurface, NodeBeyondTheReachOfAFoldedSegmentDoesNotTouch) {
  auto m = base_model(pm::ContactKind::AutomaticSurfaceToSurface, 2e11, 2e11);
  const Real h = 0.05, reach = kThick, dz = 1.5 * reach;
  add_fold(m, h);
  add_grid(m, 1, 1, 1, 0.001, 0.5 * h - 0.0005, 0.5 * h - 0.0005, -dz);  // a 1 mm shell under the hinge
  auto sc = make_scene(std::move(m), 1e-3);
  const auto& st = *sc->stage;
  step(*sc, 1e-9);
  EXPECT_EQ(st.stats().in_contact, 0u);
  for (const auto& f : sc->s.nodes.f) EXPECT_EQ(f.norm(), 0);
  EXPECT_EQ(st.sliding_energy(), 0);
  // moved to 0.9 of the reach below the hinge it touches, pushed away from it (down)
  for (Index i = 4; i < 8; ++i) sc->s.nodes.x[i][2] = -0.9 * reach;
  step(*sc, 1e-9);
  EXPECT_GT(st.stats().in_contact, 0u);
  for (Index i = 4; i < 8; ++i) EXPECT_LT(sc->s.nodes.f[i][2], 0) << i;
}

// The same fold: the push rises from zero as a node comes within the reach of the hinge (the
// gap is the distance to the surface there, not the triangle's signed distance), so that no
// spring appears compressed at once; it pushes along p - q (straight down, away from the hinge).
TEST(SurfaceToSurface, PushOverAFoldedSegmentRisesFromZeroAtTheReach) {
  auto m = base_model(pm::ContactKind::AutomaticSurfaceToSurface, 2e11, 2e11);
  const Real h = 0.05, reach = kThick;
  add_fold(m, h);
  add_grid(m, 1, 1, 1, 0.001, 0.5 * h - 0.0005, 0.5 * h - 0.0005, -1.5 * reach);
  auto sc = make_scene(std::move(m), 1e-3);
  const std::vector<Vec3> x0 = sc->s.nodes.x;
  auto push_at = [&](Real z) { return force_on_grid_at(*sc, x0, z); };
  const Vec3 half = push_at(-0.5 * reach), edge = push_at(-0.99 * reach);
  ASSERT_LT(half[2], 0);
  // the penetration is 0.5 and 0.01 of the reach (the triangle's signed distance would give
  // 0.71 and 0.43 of it)
  EXPECT_NEAR(edge[2] / half[2], 0.02, 0.005);
  EXPECT_LT(std::abs(half[0]) + std::abs(half[1]), 1e-6 * std::abs(half[2]));
}

// The same fold: a node that touched the valley above the hinge (in contact on the triangles'
// upper side) and is then found below the hinge, farther than the reach from the surface but
// more than the reach from the triangles' plane on its other side, has not passed through the
// shell: its side is taken afresh and it touches nothing (before, it was pushed back up with
// the reach plus its distance from the plane: the perfectly plastic tube crush gained 235 J of
// spring energy in one sample).
TEST(SurfaceToSurface, NodeBelowAFoldBeyondTheReachHasNotCrossedIt) {
  auto m = base_model(pm::ContactKind::AutomaticSurfaceToSurface, 2e11, 2e11);
  const Real h = 0.05, reach = kThick;
  add_fold(m, h);
  add_grid(m, 1, 1, 1, 0.001, 0.5 * h - 0.0005, 0.5 * h - 0.0005, 0.5 * reach);
  auto sc = make_scene(std::move(m), 1e-3);
  const std::vector<Vec3> x0 = sc->s.nodes.x;
  auto force_at = [&](Real z) { return force_on_grid_at(*sc, x0, z); };
  EXPECT_GT(force_at(0.5 * reach)[2], 0);  // in the valley, within the reach: pushed up
  const Vec3 below = force_at(-2 * reach);  // 2 reach from the hinge, 1.15 reach from the plane
  EXPECT_EQ(below.norm(), 0);
  EXPECT_EQ(sc->stage->stats().in_contact, 0u);
}

// A flat shell remembers the side of a node that passed through its contact zone and pushes
// it back however deep it went; a node found on the other side without having touched (it
// was farther than the reach at the last probe) has crossed nothing and takes its new side.
TEST(SurfaceToSurface, OnlyANodeThatTouchedIsPushedBackThroughTheShell) {
  auto m = base_model(pm::ContactKind::AutomaticSurfaceToSurface, 2e11, 2e11);
  const Real reach = kThick;
  add_grid(m, 0, 1, 1, 0.05, 0, 0, 0);
  add_grid(m, 1, 1, 1, 0.001, 0.02, 0.02, 2 * reach);
  auto sc = make_scene(std::move(m), 1e-3);
  const std::vector<Vec3> x0 = sc->s.nodes.x;
  auto force_at = [&](Real z) { return force_on_grid_at(*sc, x0, z)[2]; };
  EXPECT_EQ(force_at(2 * reach), 0);      // above, out of reach
  EXPECT_EQ(force_at(-1.2 * reach), 0);   // below without having touched: not crossed
  EXPECT_LT(force_at(-0.5 * reach), 0);   // below within the reach: pushed down
  EXPECT_EQ(force_at(-2 * reach), 0);     // left the zone below
  EXPECT_EQ(force_at(2 * reach), 0);      // found above, not having touched since
  const Real above = force_at(0.5 * reach);  // touching from above
  ASSERT_GT(above, 0);
  EXPECT_NEAR(force_at(-0.5 * reach) / above, 3.0, 1e-6);  // carried past the mid-surface: pushed back up
  EXPECT_NEAR(force_at(-1.2 * reach) / above, 4.4, 1e-6);  // and deeper, still touching: still pushed back
}

TEST(SurfaceToSurface, BitIdenticalForOneAndTwoThreads) {
  // two 12 x 12 plates meeting with friction, every loop on its parallel path
  pc::SurfaceToSurfaceStage::set_parallel_min(0);
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    auto m = base_model(pm::ContactKind::AutomaticSurfaceToSurface, 2e11, 7e10);
    m.contacts[0].fs = m.contacts[0].fd = 0.3;
    m.contacts[0].vdc = 20;
    add_grid(m, 0, 12, 12, 0.005, 0, 0, 0);
    add_grid(m, 1, 12, 12, 0.005, 0.0011, 0.0017, 0.0021);
    auto sc = make_scene(std::move(m), 2e-4);
    auto& n = sc->s.nodes;
    for (std::size_t i = 0; i < n.size(); ++i)
      n.v[i] = n.x[i][2] > 0.001 ? Vec3(0.7 + 0.01 * n.x[i][0], 0.2, -3.0 - 40 * n.x[i][1]) : Vec3::Zero();
    std::vector<Vec3> trace;
    for (int c = 0; c < 400; ++c) {
      step(*sc, 2e-7);
      trace.insert(trace.end(), n.f.begin(), n.f.end());
    }
    EXPECT_GT(sc->stage->stats().pairs, 0u);
    return std::make_pair(trace, sc->stage->sliding_energy());
  };
  const auto one = run(1);
  const auto two = run(2);
  omp_set_num_threads(omp_get_num_procs());
  pc::SurfaceToSurfaceStage::set_parallel_min(4096);
  ASSERT_EQ(one.first.size(), two.first.size());
  EXPECT_EQ(std::memcmp(one.first.data(), two.first.data(), one.first.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(&one.second, &two.second, sizeof(Real)), 0);
  bool touched = false;
  for (const auto& f : one.first) touched = touched || f.squaredNorm() > 0;
  EXPECT_TRUE(touched);
}

TEST(SurfaceToSurface, SoftConstraintAndBirthTime) {
  // SOFT = 1: k = max(k0, 0.5 SOFSCL m* / dt_c^2); before BT nothing acts
  auto make = [](int soft, Real bt) {
    auto m = base_model(pm::ContactKind::AutomaticSurfaceToSurface, 2e11, 7e10);
    m.contacts[0].soft = soft;
    m.contacts[0].bt = bt;
    add_grid(m, 0, 2, 2, 0.01, 0, 0, 0);
    add_grid(m, 1, 2, 2, 0.01, 0.003, 0.003, 0.0019);
    return make_scene(std::move(m), 1e-3);
  };
  const Real k_soft = kc::penalty_shell(0.1, kc::bulk_modulus(7e10, 0.3), 1e-4, std::sqrt(2.0) * 0.01);
  auto sc = make(1, 0);
  const Real dt = 1e-6;
  const Real k1 = kc::soft_constraint(0.1, 1e-3, dt);
  ASSERT_GT(k1, k_soft);
  EXPECT_NEAR(sc->stage->stiffness(0, 4, dt), k1, 1e-12 * k1);
  EXPECT_NEAR(sc->stage->stiffness(0, 4, 1e-4), k_soft, 1e-9 * k_soft);  // k0 wins for a large step
  auto late = make(0, 1.0);
  step(*late, 1e-7);
  EXPECT_EQ(late->stage->stats().in_contact, 0u);
  for (const auto& f : late->s.nodes.f) EXPECT_EQ(f.squaredNorm(), 0);
  auto now = make(0, 0);
  step(*now, 1e-7);
  EXPECT_GT(now->stage->stats().in_contact, 0u);
}

TEST(SurfaceToSurface, ContactThicknessOverridesAndScales) {
  // SAST / SFSAT set side A's node offset, SBST / SFSBT side B's segment offset
  auto m = base_model(pm::ContactKind::AutomaticSurfaceToSurface, 2e11, 7e10);
  m.contacts[0].sst = 0.004;
  m.contacts[0].sfst = 0.5;
  m.contacts[0].mst = 0.006;
  m.contacts[0].sfmt = 2.0;
  add_grid(m, 0, 2, 2, 0.01, 0, 0, 0);
  add_grid(m, 1, 2, 2, 0.01, 0.003, 0.003, 0.0019);
  auto sc = make_scene(std::move(m), 1e-3);
  const auto& st = *sc->stage;
  EXPECT_DOUBLE_EQ(st.node_offset(0), 0.5 * 0.004 * 0.5);   // A node
  EXPECT_DOUBLE_EQ(st.segments()[0].offset, 0.5 * 0.004 * 0.5);
  EXPECT_DOUBLE_EQ(st.node_offset(9), 0.5 * 0.006 * 2.0);   // B node
  EXPECT_DOUBLE_EQ(st.segments()[4].offset, 0.5 * 0.006 * 2.0);
}
