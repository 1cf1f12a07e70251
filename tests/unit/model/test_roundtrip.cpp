// SPDX-License-Identifier: MIT
/// @file
/// @brief Round trip: deck -> write_deck -> read -> build gives the same model (counts and key values).
#include <gtest/gtest.h>

#include <sstream>

#include "keyword/writer.hpp"
#include "test_helpers.hpp"

using namespace pontoon;

namespace {

const char* const kDeck = R"(*KEYWORD
*TITLE
round trip
*PARAMETER
Rvimp          -12.5
*CONTROL_TERMINATION
0.015
*CONTROL_TIMESTEP
0.0,0.67
*NODE
1,0,0,0
2,1.0e-3,0,0
3,1.0e-3,1.0e-3,0
4,0,1.0e-3,0
11,0,0,0.5
12,0.1234567890123,0,0.5
*ELEMENT_SHELL
1,2,1,2,3,4
*ELEMENT_SPH
11,1,1.0e-7,12
*PART
water
1,1,1,1
plate
2,2,2
*SECTION_SPH
1,1.1
*SECTION_SHELL
2,16,0.8333,3
0.002,0.002,0.002,0.002
*MAT_NULL
1,998.2,-100.0,8.9e-4
*MAT_RIGID
2,7850,2.1e11,0.3
*EOS_GRUNEISEN
1,1480.0,2.56,-1.986,0.2268,0.4934,1.3937
*INITIAL_VELOCITY_NODE
11,0,0,&vimp
12,0,0,&vimp
*CONTACT_AUTOMATIC_NODES_TO_SURFACE
1,2,3,3
0.1
0,0
*BOUNDARY_SPH_SYMMETRY_PLANE
0,0,0,0,1,0
*END
)";

void expect_same(const model::Model& a, const model::Model& b) {
  EXPECT_EQ(a.title, b.title);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t k = 0; k < a.nodes.size(); ++k) {
    EXPECT_EQ(a.nodes.id[k], b.nodes.id[k]);
    EXPECT_EQ(a.nodes.x[k], b.nodes.x[k]) << "node " << a.nodes.id[k];
  }
  ASSERT_EQ(a.shells.size(), b.shells.size());
  EXPECT_EQ(a.shells.nodes, b.shells.nodes);
  ASSERT_EQ(a.sph.size(), b.sph.size());
  EXPECT_EQ(a.sph.mass, b.sph.mass);
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (std::size_t k = 0; k < a.parts.size(); ++k) {
    EXPECT_EQ(a.parts[k].id, b.parts[k].id);
    EXPECT_EQ(a.parts[k].title, b.parts[k].title);
    EXPECT_EQ(a.parts[k].section, b.parts[k].section);
    EXPECT_EQ(a.parts[k].material, b.parts[k].material);
    EXPECT_EQ(a.parts[k].eos, b.parts[k].eos);
  }
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (std::size_t k = 0; k < a.materials.size(); ++k) EXPECT_EQ(a.materials[k].density, b.materials[k].density);
  const auto& ga = std::get<kernels::eos::GruneisenParams>(a.eos[0].params);
  const auto& gb = std::get<kernels::eos::GruneisenParams>(b.eos[0].params);
  EXPECT_EQ(ga.c, gb.c);
  EXPECT_EQ(ga.s2, gb.s2);
  EXPECT_EQ(ga.a, gb.a);
  const auto& sa = std::get<model::ShellSection>(a.sections[1].data);
  const auto& sb = std::get<model::ShellSection>(b.sections[1].data);
  EXPECT_EQ(sa.elform, sb.elform);
  EXPECT_EQ(sa.shrf, sb.shrf);
  EXPECT_EQ(sa.nip, sb.nip);
  EXPECT_EQ(sa.t, sb.t);
  ASSERT_EQ(a.initial_node_velocities.size(), b.initial_node_velocities.size());
  EXPECT_EQ(a.initial_node_velocities[1].v, b.initial_node_velocities[1].v);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  EXPECT_EQ(a.contacts[0].fs, b.contacts[0].fs);
  EXPECT_EQ(a.termination.endtim, b.termination.endtim);
  EXPECT_EQ(a.timestep.tssfac, b.timestep.tssfac);
  EXPECT_EQ(a.sph_symmetry_planes.size(), b.sph_symmetry_planes.size());
  EXPECT_EQ(a.physics.sph, b.physics.sph);
  EXPECT_EQ(a.physics.rigid, b.physics.rigid);
  EXPECT_EQ(a.physics.contact, b.physics.contact);
}

class RoundTrip : public ::testing::TestWithParam<keyword::Format> {};

}  // namespace

TEST_P(RoundTrip, WrittenDeckBuildsTheSameModel) {
  auto first = test::build(kDeck);
  ASSERT_FALSE(first.diag.has_errors()) << first.messages();
  EXPECT_DOUBLE_EQ(first.m.initial_node_velocities[0].v.z(), -12.5);
  std::ostringstream text;
  keyword::write_deck(first.deck, text, GetParam());
  auto second = test::build(text.str());
  ASSERT_FALSE(second.diag.has_errors()) << second.messages() << "\n--- written deck ---\n" << text.str();
  expect_same(first.m, second.m);
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip,
                         ::testing::Values(keyword::Format::Fixed, keyword::Format::Long, keyword::Format::I10,
                                           keyword::Format::Free));
