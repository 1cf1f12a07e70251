// SPDX-License-Identifier: MIT
/// @file
/// @brief Each keyword the model needs binds with the right values and LS-DYNA defaults.
#include <gtest/gtest.h>

#include "test_helpers.hpp"

using namespace pontoon;
using pontoon::test::build;
using pontoon::test::kTermination;

namespace {

const char* const kSphDeck = R"(*KEYWORD
*TITLE
sph block
*CONTROL_TERMINATION
0.02,,,,
*CONTROL_SPH
0,,,0,0,,,
*CONTROL_TIMESTEP
0.0,0.0
*SECTION_SPH
1
*MAT_NULL
1,1000.0,-10.0,0.001
*EOS_GRUNEISEN
21,1482.0,1.79,0.0,0.0,0.5,0.0,0.0
0.0
*PART
water
1,1,1,21
*NODE
1,0.0,0.0,0.0
2,0.1,0.0,0.0
3,0.2,0.0,0.0
4,0.3,0.0,0.0
*ELEMENT_SPH
1,1,0.001,3
4,1,-1.0e-6
*BOUNDARY_SPH_SYMMETRY_PLANE
0.0,0.0,0.0,1.0,0.0,0.0
*DATABASE_GLSTAT
1.0e-4
*DATABASE_BINARY_D3PLOT
1.0e-3
*DATABASE_HISTORY_SPH
2,4
*END
)";

}  // namespace

TEST(ModelBind, SphDeckValuesAndDefaults) {
  auto b = build(kSphDeck);
  ASSERT_FALSE(b.diag.has_errors()) << b.messages();
  const auto& m = b.m;
  EXPECT_EQ(m.title, "sph block");
  EXPECT_EQ(m.nodes.size(), 4u);
  ASSERT_EQ(m.sph.size(), 4u);  // NEND: particles 1..3 generated with the same PID and MASS
  EXPECT_EQ(m.sph.id[1], 2);
  EXPECT_DOUBLE_EQ(m.sph.mass[2], 0.001);
  EXPECT_DOUBLE_EQ(m.sph.mass[3], -1.0e-6);  // volume: the sign is kept
  EXPECT_EQ(m.sph.node[3], m.nodes.index.find(4));
  EXPECT_EQ(m.sph.part[0], 0);

  ASSERT_EQ(m.sections.size(), 1u);
  const auto& sph = std::get<model::SphSection>(m.sections[0].data);
  EXPECT_DOUBLE_EQ(sph.cslh, 1.2);
  EXPECT_DOUBLE_EQ(sph.hmin, 0.2);
  EXPECT_DOUBLE_EQ(sph.hmax, 2.0);
  EXPECT_DOUBLE_EQ(sph.death, 1e20);

  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].kind, model::MaterialKind::Null);
  const auto& null = std::get<kernels::material::NullParams>(m.materials[0].params);
  EXPECT_DOUBLE_EQ(null.ro, 1000.0);
  EXPECT_DOUBLE_EQ(null.pc, -10.0);
  EXPECT_DOUBLE_EQ(null.mu, 0.001);
  EXPECT_DOUBLE_EQ(m.materials[0].density, 1000.0);

  ASSERT_EQ(m.eos.size(), 1u);
  const auto& g = std::get<kernels::eos::GruneisenParams>(m.eos[0].params);
  EXPECT_EQ(m.eos[0].id, 21);
  EXPECT_DOUBLE_EQ(g.c, 1482.0);
  EXPECT_DOUBLE_EQ(g.s1, 1.79);
  EXPECT_DOUBLE_EQ(g.gamma0, 0.5);
  EXPECT_DOUBLE_EQ(g.v0, 1.0);  // V0 0 -> 1

  ASSERT_EQ(m.parts.size(), 1u);
  EXPECT_EQ(m.parts[0].title, "water");
  EXPECT_EQ(m.parts[0].section, 0);
  EXPECT_EQ(m.parts[0].material, 0);
  EXPECT_EQ(m.parts[0].eos, 0);
  EXPECT_EQ(m.parts[0].hourglass, kInvalidIndex);
  EXPECT_EQ(m.parts[0].element_kind, 3);

  EXPECT_DOUBLE_EQ(m.termination.endtim, 0.02);
  EXPECT_DOUBLE_EQ(m.termination.endmas, 1e8);
  EXPECT_EQ(m.sph_control.ncbs, 1);      // 0 -> 1
  EXPECT_EQ(m.sph_control.idim, 3);      // 0 -> 3
  EXPECT_EQ(m.sph_control.nmneigh, 150); // 0 -> 150
  EXPECT_DOUBLE_EQ(m.sph_control.dt, 1e20);
  EXPECT_DOUBLE_EQ(m.sph_control.maxv, 1e15);
  EXPECT_EQ(m.sph_control.isymp, 100);
  EXPECT_DOUBLE_EQ(m.timestep.tssfac, 0.9);  // 0 -> 0.9

  ASSERT_EQ(m.sph_symmetry_planes.size(), 1u);
  EXPECT_DOUBLE_EQ(m.sph_symmetry_planes[0].head.x(), 1.0);
  EXPECT_DOUBLE_EQ(m.output.glstat.dt, 1.0e-4);
  EXPECT_DOUBLE_EQ(m.output.d3plot.dt, 1.0e-3);
  ASSERT_EQ(m.output.history_sph.size(), 2u);
  EXPECT_EQ(m.output.history_sph[1], 3);

  EXPECT_TRUE(m.physics.sph);
  EXPECT_FALSE(m.physics.solids);
  EXPECT_FALSE(m.physics.shells);
  EXPECT_FALSE(m.physics.rigid);
  EXPECT_FALSE(m.physics.contact);
  EXPECT_FALSE(m.physics.composites);
}

TEST(ModelBind, SolidsHourglassCurvesControls) {
  auto b = build(std::string(kTermination) + R"(*NODE
1,0,0,0
2,1,0,0
3,1,1,0
4,0,1,0
5,0,0,1
6,1,0,1
7,1,1,1
8,0,1,1
*ELEMENT_SOLID
10,1,1,2,3,4,5,6,7,8
11,1,1,2,3,4
*PART
block
1,2,3,0,4
*SECTION_SOLID
2,0
*MAT_ELASTIC
3,7800.0,2.1e11,0.3
*HOURGLASS
4,0,0.0,,0.0,0.0
*CONTROL_HOURGLASS
0,0.0
*CONTROL_BULK_VISCOSITY
0.0,0.0,0
*CONTROL_ENERGY
0,0,0,0
*DEFINE_CURVE
7,0,2.0,0.0,1.0,0.0
0.0,0.0
1.0,10.0
2.0,10.0
*CONTROL_SHELL
0.0,0,0,0,0,0,0,0
*CONTROL_CONTACT
0.0,0.0,0,0,0
)");
  ASSERT_FALSE(b.diag.has_errors()) << b.messages();
  const auto& m = b.m;
  ASSERT_EQ(m.solids.size(), 2u);
  EXPECT_EQ(m.solids.nodes[0][7], m.nodes.index.find(8));
  // Tetrahedron given with four nodes: N5..N8 repeat N4.
  EXPECT_EQ(m.solids.nodes[1][4], m.nodes.index.find(4));
  EXPECT_EQ(m.solids.nodes[1][7], m.nodes.index.find(4));
  const auto& sec = std::get<model::SolidSection>(m.sections[0].data);
  EXPECT_EQ(sec.elform, 1);  // ELFORM 0 -> 1
  const auto& el = std::get<kernels::material::ElasticParams>(m.materials[0].params);
  EXPECT_DOUBLE_EQ(el.e, 2.1e11);
  EXPECT_DOUBLE_EQ(el.pr, 0.3);
  ASSERT_EQ(m.hourglass.size(), 1u);
  EXPECT_EQ(m.hourglass[0].ihq, 1);          // IHQ 0 -> 1
  EXPECT_DOUBLE_EQ(m.hourglass[0].qm, 0.1);  // QM 0 -> 0.1
  EXPECT_DOUBLE_EQ(m.hourglass[0].q1, 1.5);
  EXPECT_DOUBLE_EQ(m.hourglass[0].q2, 0.06);
  EXPECT_DOUBLE_EQ(m.hourglass[0].qb, 0.1);  // QB, QW blank -> QM (LS-DYNA)
  EXPECT_DOUBLE_EQ(m.hourglass[0].qw, 0.1);
  EXPECT_EQ(m.parts[0].hourglass, 0);
  EXPECT_EQ(m.hourglass_default.ihq, 1);
  EXPECT_DOUBLE_EQ(m.hourglass_default.qm, 0.1);
  EXPECT_DOUBLE_EQ(m.bulk_viscosity.q1, 1.5);  // Q1 0 -> 1.5
  EXPECT_DOUBLE_EQ(m.bulk_viscosity.q2, 0.06); // Q2 0 -> 0.06
  EXPECT_EQ(m.bulk_viscosity.type, 1);
  EXPECT_EQ(m.energy.hgen, 1);
  EXPECT_EQ(m.energy.rwen, 2);
  EXPECT_EQ(m.shell_control.theory, 2);
  EXPECT_EQ(m.shell_control.irnxx, -1);
  EXPECT_DOUBLE_EQ(m.shell_control.wrpang, 20.0);
  EXPECT_DOUBLE_EQ(m.contact_control.slsfac, 0.1);
  EXPECT_EQ(m.contact_control.islchk, 1);
  // Curve: SFA = 2, SFO 0 -> 1, OFFA = 1: x = 2 (a + 1).
  ASSERT_EQ(m.curves.size(), 1u);
  const auto& c = m.curves[0];
  ASSERT_EQ(c.a.size(), 3u);
  EXPECT_DOUBLE_EQ(c.a[0], 2.0);
  EXPECT_DOUBLE_EQ(c.a[1], 4.0);
  EXPECT_DOUBLE_EQ(c.o[1], 10.0);
  EXPECT_DOUBLE_EQ(c.eval(0.0), 0.0);   // constant before the first point
  EXPECT_DOUBLE_EQ(c.eval(3.0), 5.0);   // linear in between
  EXPECT_DOUBLE_EQ(c.eval(100.0), 10.0);// constant after the last point
  EXPECT_TRUE(m.physics.solids);
  EXPECT_FALSE(m.physics.sph);
}

// *HOURGLASS QB and QW (the shells' bending and warping coefficients) default to QM, given
// or defaulted, and are kept when given.
TEST(ModelBind, HourglassShellCoefficientsDefaultToQm) {
  auto b = build(std::string(kTermination) + R"(*HOURGLASS
1,6,1.0
*HOURGLASS
2,4,0.0
*HOURGLASS
3,4,0.05,,,,0.2,0.3
)");
  ASSERT_FALSE(b.diag.has_errors()) << b.messages();
  const auto& h = b.m.hourglass;
  ASSERT_EQ(h.size(), 3u);
  EXPECT_DOUBLE_EQ(h[0].qb, 1.0);
  EXPECT_DOUBLE_EQ(h[0].qw, 1.0);
  EXPECT_DOUBLE_EQ(h[1].qb, 0.1);
  EXPECT_DOUBLE_EQ(h[1].qw, 0.1);
  EXPECT_DOUBLE_EQ(h[2].qm, 0.05);
  EXPECT_DOUBLE_EQ(h[2].qb, 0.2);
  EXPECT_DOUBLE_EQ(h[2].qw, 0.3);
}

TEST(ModelBind, ShellsRigidMotionSpc) {
  auto b = build(std::string(kTermination) + R"(*NODE
1,0,0,0
2,1,0,0
3,1,1,0
4,0,1,0
*ELEMENT_SHELL_THICKNESS
1,1,1,2,3,4
0.01,0.01,0.01,0.01,30.0
2,1,1,2,3
0.0,0.0,0.0,0.0
*PART
plate
1,5,6
*SECTION_SHELL
5,0,0.0,0,0,0,0,0
0.02,0.02,0.02,0.02
*MAT_RIGID
6,7800.0,2.0e11,0.3
1.0,7,7
*DEFINE_CURVE
9
0.0,1.0
1.0,1.0
*DEFINE_VECTOR
3,0,0,0,0,0,2
*BOUNDARY_PRESCRIBED_MOTION_RIGID
1,3,0,9,0.0,0,0.0
*BOUNDARY_PRESCRIBED_MOTION_RIGID
1,4,2,9,2.0,3,0.5,0.1
*SET_NODE_LIST
20
1,2,0,3
*BOUNDARY_SPC_SET
20,0,1,1,1,0,0,0
*BOUNDARY_SPC_NODE
4,0,0,0,1,1,1,1
)");
  ASSERT_FALSE(b.diag.has_errors()) << b.messages();
  const auto& m = b.m;
  ASSERT_EQ(m.shells.size(), 2u);
  EXPECT_DOUBLE_EQ(m.shells.thickness[0][2], 0.01);
  EXPECT_DOUBLE_EQ(m.shells.beta[0], 30.0);
  EXPECT_EQ(m.shells.nodes[1][3], m.shells.nodes[1][2]);  // triangle: N4 = N3
  const auto& sh = std::get<model::ShellSection>(m.sections[0].data);
  EXPECT_EQ(sh.elform, 2);      // 0 -> 2
  EXPECT_EQ(sh.nip, 2);         // 0 -> 2
  EXPECT_DOUBLE_EQ(sh.shrf, 1.0);  // 0 -> 1
  EXPECT_DOUBLE_EQ(sh.t[3], 0.02);
  const auto& rp = std::get<kernels::material::RigidParams>(m.materials[0].params);
  EXPECT_DOUBLE_EQ(rp.cmo, 1.0);
  EXPECT_DOUBLE_EQ(rp.con1, 7.0);
  ASSERT_EQ(m.prescribed_motions.size(), 2u);
  const auto& pm0 = m.prescribed_motions[0];
  EXPECT_EQ(pm0.target, model::MotionTarget::RigidPart);
  EXPECT_EQ(pm0.index, 0);
  EXPECT_EQ(pm0.dof, 3);
  EXPECT_EQ(pm0.curve, 0);
  EXPECT_DOUBLE_EQ(pm0.sf, 1.0);       // SF 0 -> 1
  EXPECT_DOUBLE_EQ(pm0.death, 1e28);   // DEATH 0 -> 1e28
  const auto& pm1 = m.prescribed_motions[1];
  EXPECT_EQ(pm1.vad, 2);
  EXPECT_DOUBLE_EQ(pm1.sf, 2.0);
  EXPECT_DOUBLE_EQ(pm1.direction.z(), 1.0);  // from VID 3, normalised
  EXPECT_DOUBLE_EQ(pm1.death, 0.5);
  EXPECT_DOUBLE_EQ(pm1.birth, 0.1);
  ASSERT_EQ(m.node_sets.size(), 1u);
  EXPECT_EQ(m.node_sets[0].nodes.size(), 3u);  // 0 entries skipped
  ASSERT_EQ(m.spcs.size(), 4u);                // set expanded per node + one node
  EXPECT_EQ(m.spcs[0].dof, 0b000111);
  EXPECT_EQ(m.spcs[3].dof, 0b111100);
  EXPECT_TRUE(m.physics.shells);
  EXPECT_TRUE(m.physics.rigid);
}

TEST(ModelBind, CompositeAndContact) {
  auto b = build(std::string(kTermination) + R"(*NODE
1,0,0,0
2,1,0,0
3,1,1,0
4,0,1,0
*ELEMENT_SHELL
1,1,1,2,3,4
*PART_COMPOSITE
laminate
1,0,0.0,0.0,0.0,0,0,0
2,0.001,0.0,0,2,0.001,90.0,0
*MAT_054
2,1600.0,1.3e11,9.0e9,,0.02
5.0e9,5.0e9,5.0e9



1.2e9,2.0e9,2.0e8,5.0e7,8.0e7
*SET_PART_LIST
3
1
*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID
12,impact
1,3,3,2
0.2,0.1
0.0,0.0
)");
  ASSERT_FALSE(b.diag.has_errors()) << b.messages();
  const auto& m = b.m;
  ASSERT_EQ(m.parts.size(), 1u);
  const auto& p = m.parts[0];
  EXPECT_TRUE(p.composite);
  ASSERT_EQ(p.plies.size(), 2u);
  EXPECT_DOUBLE_EQ(p.plies[1].beta, 90.0);
  EXPECT_EQ(p.plies[0].material, 0);
  ASSERT_GE(p.section, 0);
  const auto& sh = std::get<model::ShellSection>(m.sections[p.section].data);
  EXPECT_EQ(sh.elform, 2);
  EXPECT_EQ(sh.nip, 2);
  EXPECT_DOUBLE_EQ(sh.t[0], 0.002);
  const auto& cd = std::get<kernels::material::CompositeDamageParams>(m.materials[0].params);
  EXPECT_DOUBLE_EQ(cd.ea, 1.3e11);
  EXPECT_DOUBLE_EQ(cd.prba, 0.02);
  EXPECT_DOUBLE_EQ(cd.crit, 54.0);
  EXPECT_DOUBLE_EQ(cd.soft, 1.0);
  EXPECT_DOUBLE_EQ(cd.ycfac, 2.0);
  ASSERT_EQ(m.contacts.size(), 1u);
  const auto& c = m.contacts[0];
  EXPECT_EQ(c.id, 12);
  EXPECT_EQ(c.title, "impact");
  EXPECT_EQ(c.sstyp, model::SetType::Part);
  EXPECT_EQ(c.mstyp, model::SetType::PartSet);
  EXPECT_EQ(c.ssid, 0);
  EXPECT_EQ(c.msid, 0);
  EXPECT_DOUBLE_EQ(c.fs, 0.2);
  EXPECT_DOUBLE_EQ(c.sfs, 1.0);   // 0 -> 1
  EXPECT_DOUBLE_EQ(c.sfm, 1.0);   // 0 -> 1
  EXPECT_DOUBLE_EQ(c.dt, 1e20);   // 0 -> 1e20
  EXPECT_TRUE(m.physics.composites);
  EXPECT_TRUE(m.physics.contact);
}

TEST(ModelBind, SetsInitialLoadsConstraints) {
  auto b = build(std::string(kTermination) + R"(*NODE
1,0,0,0
2,1,0,0
3,1,1,0
5,0,1,0
*SET_NODE_LIST_GENERATE
1
1,3
*SET_SEGMENT
2
1,2,3,5
*INITIAL_VELOCITY
1
0.0,0.0,-5.0
*INITIAL_VELOCITY_NODE
5,1.0,2.0,3.0
*INITIAL_VELOCITY_GENERATION
0,2,10.0,1.0,0.0,0.0
0.0,0.0,0.0,0.0,0.0,2.0
*DEFINE_CURVE
1
0.0,9.81
1.0,9.81
*LOAD_BODY_Z
1,0.0
*DEFINE_BOX
4,-1,1,-1,1,-1,1
*CONSTRAINED_NODAL_RIGID_BODY
100,0,1
*DATABASE_HISTORY_NODE
1,5
*DATABASE_HISTORY_NODE_SET
1
)");
  ASSERT_FALSE(b.diag.has_errors()) << b.messages();
  const auto& m = b.m;
  ASSERT_EQ(m.node_sets.size(), 1u);
  EXPECT_EQ(m.node_sets[0].nodes.size(), 3u);  // 1..3 (node 4 does not exist)
  ASSERT_EQ(m.segment_sets.size(), 1u);
  EXPECT_EQ(m.segment_sets[0].segments[0][3], m.nodes.index.find(5));
  ASSERT_EQ(m.initial_velocities.size(), 1u);
  EXPECT_EQ(m.initial_velocities[0].node_set, 0);
  EXPECT_DOUBLE_EQ(m.initial_velocities[0].v.z(), -5.0);
  ASSERT_EQ(m.initial_node_velocities.size(), 1u);
  EXPECT_EQ(m.initial_node_velocities[0].node, m.nodes.index.find(5));
  EXPECT_DOUBLE_EQ(m.initial_node_velocities[0].v.y(), 2.0);
  ASSERT_EQ(m.initial_velocity_generations.size(), 1u);
  EXPECT_EQ(m.initial_velocity_generations[0].styp, 2);
  EXPECT_DOUBLE_EQ(m.initial_velocity_generations[0].omega, 10.0);
  EXPECT_DOUBLE_EQ(m.initial_velocity_generations[0].axis.z(), 1.0);  // normalised
  ASSERT_EQ(m.body_loads.size(), 1u);
  EXPECT_EQ(m.body_loads[0].axis, 2);
  EXPECT_DOUBLE_EQ(m.body_loads[0].sf, 1.0);  // 0 -> 1
  EXPECT_EQ(m.body_loads[0].curve, 0);
  ASSERT_EQ(m.boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(m.boxes[0].max.y(), 1.0);
  ASSERT_EQ(m.nodal_rigid_bodies.size(), 1u);
  EXPECT_EQ(m.nodal_rigid_bodies[0].node_set, 0);
  EXPECT_EQ(m.output.history_nodes.size(), 5u);
}

TEST(ModelBind, OrderInTheDeckDoesNotMatter) {
  // Elements, parts and sets before the nodes, sections and materials they use.
  auto b = build(R"(*SET_NODE_LIST
1
1,2
*BOUNDARY_SPC_SET
1,0,1,1,1
*ELEMENT_SHELL
1,1,1,2,3,4
*PART
p
1,1,1
*CONTROL_TERMINATION
1.0
*SECTION_SHELL
1
0.1,0.1,0.1,0.1
*MAT_ELASTIC
1,1.0,1.0,0.3
*NODE
1,0,0,0
2,1,0,0
3,1,1,0
4,0,1,0
)");
  ASSERT_FALSE(b.diag.has_errors()) << b.messages();
  EXPECT_EQ(b.m.shells.part[0], 0);
  EXPECT_EQ(b.m.shells.nodes[0][3], 3);
  EXPECT_EQ(b.m.spcs.size(), 2u);
}

TEST(ModelBind, ParsedKeywordWarnsOncePerKeyword) {
  auto b = build(std::string(kTermination) + R"(*CONTROL_ACCURACY
1
*CONTROL_ACCURACY
1
)");
  EXPECT_FALSE(b.diag.has_errors()) << b.messages();
  EXPECT_EQ(b.count("*CONTROL_ACCURACY is read but not simulated"), 1u) << b.messages();
  const Diagnostic* d = b.find("*CONTROL_ACCURACY is read but not simulated");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->severity, Severity::Warning);
  EXPECT_EQ(d->loc.file, "deck.k");
  EXPECT_EQ(d->loc.line, 3);
}

TEST(ModelBind, FixedFormatColumns) {
  auto b = build(R"(*KEYWORD
*CONTROL_TERMINATION
$#  endtim    endcyc     dtmin    endeng    endmas
    1.0e-3
*NODE
       1             0.0             0.0             5.0       0       0
       2             1.5            -2.0             5.0       7       3
*SECTION_SPH
$#   secid      cslh      hmin      hmax    sphini     death     start   sphkern
         1       1.3       0.0       3.0
*MAT_NULL
         1    1.0e-9   -1.0e-3    1.0e-9
*EOS_GRUNEISEN
         1  1480.0e3      1.92       0.0       0.0       0.1
       1.0
*PART
water
         1         1         1         1
*ELEMENT_SPH
       1       1          1.0e-9
       2       1          1.0e-9
*END
)");
  ASSERT_FALSE(b.diag.has_errors()) << b.messages();
  const auto& m = b.m;
  EXPECT_DOUBLE_EQ(m.nodes.x[1].x(), 1.5);
  EXPECT_DOUBLE_EQ(m.nodes.x[1].y(), -2.0);
  EXPECT_EQ(m.nodes.tc[1], 7);
  EXPECT_EQ(m.nodes.rc[1], 3);
  const auto& s = std::get<model::SphSection>(m.sections[0].data);
  EXPECT_DOUBLE_EQ(s.cslh, 1.3);
  EXPECT_DOUBLE_EQ(s.hmin, 0.2);  // 0 -> 0.2
  EXPECT_DOUBLE_EQ(s.hmax, 3.0);
  EXPECT_DOUBLE_EQ(std::get<kernels::eos::GruneisenParams>(m.eos[0].params).c, 1480.0e3);
  EXPECT_DOUBLE_EQ(m.termination.endtim, 1.0e-3);
}
