// SPDX-License-Identifier: MIT
/// @file
/// @brief *DEFINE_SPH_MESH_BOX: generated particle counts, positions, masses, IDs, 2-D, errors,
/// and the same particles as the explicit *NODE + *ELEMENT_SPH form.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstdint>
#include <string>

#include "test_helpers.hpp"

using namespace pontoon;
using pontoon::test::build;

namespace {

/// A water part 7 (RO 1000) and `extra` keyword text; IDIM = `idim`.
std::string deck(const std::string& extra, int idim = 3) {
  return fmt::format(R"(*KEYWORD
*CONTROL_TERMINATION
0.01
*CONTROL_SPH
1,,1.0e20,{}
*SECTION_SPH
1
*MAT_NULL
1,1000.0,-10.0,0.001
*EOS_GRUNEISEN
1,1480.0,1.92,0.0,0.0,0.1
1.0
*PART
water
7,1,1,1
{}*END
)", idim, extra);
}

}  // namespace

TEST(SphMeshBox, CountsPositionsMassesAndIds) {
  auto b = build(deck(R"(*NODE
       5             0.0             0.0             0.0
      12             1.0             0.0             0.0
*ELEMENT_SPH
5,7,1.0e-3
12,7,1.0e-3
*DEFINE_SPH_MESH_BOX
$    xmin      ymin      zmin      xlen      ylen      zlen
      -1.0       0.0       2.0       2.0       0.5       0.3
$    ipid        nx        ny        nz
         7         4         2         3
*DEFINE_SPH_MESH_BOX_TITLE
second box
       0.0       0.0       0.0       1.0       1.0       1.0
         7         1         1         1
)"));
  ASSERT_FALSE(b.diag.has_errors()) << b.messages();
  const auto& m = b.m;
  ASSERT_EQ(m.sph.size(), 2u + 24u + 1u);
  ASSERT_EQ(m.nodes.size(), 2u + 24u + 1u);
  // IDs continue after the largest node/element ID (12), x fastest, then y, then z.
  EXPECT_EQ(m.sph.id[2], 13);
  EXPECT_EQ(m.sph.id[25], 36);
  EXPECT_EQ(m.sph.id[26], 37);  // the second box follows the first
  const auto& x0 = m.nodes.x[m.sph.node[2]];
  EXPECT_DOUBLE_EQ(x0.x(), -0.75);  // cell centres: XMIN + (i + 1/2) XLEN/NX
  EXPECT_DOUBLE_EQ(x0.y(), 0.125);
  EXPECT_DOUBLE_EQ(x0.z(), 2.05);
  const auto& x1 = m.nodes.x[m.sph.node[3]];  // i = 1
  EXPECT_DOUBLE_EQ(x1.x(), -0.25);
  EXPECT_DOUBLE_EQ(x1.y(), 0.125);
  const auto& x4 = m.nodes.x[m.sph.node[2 + 4]];  // j = 1
  EXPECT_DOUBLE_EQ(x4.x(), -0.75);
  EXPECT_DOUBLE_EQ(x4.y(), 0.375);
  const auto& xl = m.nodes.x[m.sph.node[25]];  // last of the first box
  EXPECT_DOUBLE_EQ(xl.x(), 0.75);
  EXPECT_DOUBLE_EQ(xl.y(), 0.375);
  EXPECT_NEAR(xl.z(), 2.25, 1e-15);
  // mass = RO x cell volume
  EXPECT_DOUBLE_EQ(m.sph.mass[2], 1000.0 * 0.5 * 0.25 * 0.1);
  EXPECT_DOUBLE_EQ(m.sph.mass[26], 1000.0);
  EXPECT_EQ(m.sph.part[2], m.part_index.find(7));
  EXPECT_EQ(m.nodes.index.find(36), m.sph.node[25]);
  EXPECT_EQ(m.sph.index.find(37), 26);
  EXPECT_EQ(m.parts[m.part_index.find(7)].element_kind, 3);
}

TEST(SphMeshBox, IdsAfterElementIdsAndIndependentOfBlockOrder) {
  // The box comes before the nodes and the shell; its IDs still follow every node and element.
  auto b = build(deck(R"(*DEFINE_SPH_MESH_BOX
       0.0       0.0       0.0       1.0       1.0       1.0
         7         2         1         1
*PART
plate
2,2,1
*SECTION_SHELL
2,2
0.01,0.01,0.01,0.01
*NODE
1,0.0,0.0,-1.0
2,1.0,0.0,-1.0
3,1.0,1.0,-1.0
4,0.0,1.0,-1.0
*ELEMENT_SHELL
40,2,1,2,3,4
)"));
  ASSERT_FALSE(b.diag.has_errors()) << b.messages();
  ASSERT_EQ(b.m.sph.size(), 2u);
  EXPECT_EQ(b.m.sph.id[0], 41);
  EXPECT_EQ(b.m.sph.id[1], 42);
}

TEST(SphMeshBox, TwoDimensional) {
  auto b = build(deck(R"(*DEFINE_SPH_MESH_BOX
       0.0      -0.2       0.0       0.4       0.2       0.0
         7         4         2         0
)", 2));
  ASSERT_FALSE(b.diag.has_errors()) << b.messages();
  const auto& m = b.m;
  ASSERT_EQ(m.sph.size(), 8u);
  EXPECT_EQ(m.sph.id[0], 1);
  EXPECT_DOUBLE_EQ(m.sph.mass[0], 1000.0 * 0.1 * 0.1);  // per unit thickness
  for (std::size_t k = 0; k < m.sph.size(); ++k) EXPECT_DOUBLE_EQ(m.nodes.x[m.sph.node[k]].z(), 0.0);
  EXPECT_DOUBLE_EQ(m.nodes.x[m.sph.node[7]].x(), 0.35);
  EXPECT_NEAR(m.nodes.x[m.sph.node[7]].y(), -0.05, 1e-15);
  // NZ > 1 in 2-D: one layer, with a warning
  auto w = build(deck(R"(*DEFINE_SPH_MESH_BOX
       0.0       0.0       0.0       0.4       0.2       0.0
         7         4         2         5
)", 2));
  ASSERT_FALSE(w.diag.has_errors()) << w.messages();
  EXPECT_EQ(w.m.sph.size(), 8u);
  EXPECT_TRUE(w.has(Severity::Warning, "NZ = 5")) << w.messages();
}

TEST(SphMeshBox, SameParticlesAsExplicitNodes) {
  // 3 x 2 x 2 cells of 0.1 x 0.2 x 0.05 from (1, 2, -0.1), written out by hand.
  std::string nodes = "*NODE\n", elems = "*ELEMENT_SPH\n";
  int id = 1;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i, ++id) {
        nodes += fmt::format("{},{:.17g},{:.17g},{:.17g}\n", id, 1.0 + (i + 0.5) * 0.1, 2.0 + (j + 0.5) * 0.2,
                             -0.1 + (k + 0.5) * 0.05);
        elems += fmt::format("{},7,{:.17g}\n", id, 1000.0 * 0.1 * 0.2 * 0.05);
      }
  auto expl = build(deck(nodes + elems));
  auto box = build(deck(R"(*DEFINE_SPH_MESH_BOX
       1.0       2.0      -0.1       0.3       0.4       0.1
         7         3         2         2
)"));
  ASSERT_FALSE(expl.diag.has_errors()) << expl.messages();
  ASSERT_FALSE(box.diag.has_errors()) << box.messages();
  ASSERT_EQ(expl.m.sph.size(), box.m.sph.size());
  for (std::size_t k = 0; k < box.m.sph.size(); ++k) {
    EXPECT_EQ(expl.m.sph.id[k], box.m.sph.id[k]);
    EXPECT_EQ(expl.m.sph.part[k], box.m.sph.part[k]);
    EXPECT_NEAR(expl.m.sph.mass[k], box.m.sph.mass[k], 1e-15);
    const auto& a = expl.m.nodes.x[expl.m.sph.node[k]];
    const auto& c = box.m.nodes.x[box.m.sph.node[k]];
    EXPECT_NEAR((a - c).norm(), 0.0, 1e-14) << "particle " << k;
  }
}

TEST(SphMeshBox, BadInput) {
  struct Case { const char* text; const char* message; const char* field; std::uint32_t line; };
  const Case cases[] = {
      {"       0.0       0.0       0.0       1.0       1.0       1.0\n         7         0         1         1\n",
       "NX = 0", "NX", 18},
      {"       0.0       0.0       0.0       1.0      -1.0       1.0\n         7         1         1         1\n",
       "YLEN = -1", "YLEN", 17},
      {"       0.0       0.0       0.0       1.0       1.0       0.0\n         7         1         1         1\n",
       "ZLEN = 0", "ZLEN", 17},
      {"       0.0       0.0       0.0       1.0       1.0       1.0\n         9         1         1         1\n",
       "IPID = 9", "IPID", 18},
      {"       0.0       0.0       0.0       1.0       1.0       1.0\n         0         1         1         1\n",
       "IPID", "IPID", 18},
      {"       0.0       0.0       0.0       1.0       1.0       1.0\n         7     10000     10000     10000\n",
       "more than the limit of", "NX", 18},
  };
  for (const Case& c : cases) {
    auto b = build(deck(std::string("*DEFINE_SPH_MESH_BOX\n") + c.text));
    EXPECT_TRUE(b.diag.has_errors()) << c.message;
    const Diagnostic* d = b.find(c.message);
    ASSERT_NE(d, nullptr) << c.message << "\n" << b.messages();
    EXPECT_EQ(d->severity, Severity::Error);
    EXPECT_EQ(d->keyword, "*DEFINE_SPH_MESH_BOX");
    EXPECT_EQ(d->field, c.field);
    EXPECT_EQ(d->loc.line, c.line) << d->to_string();  // the card of the field
    EXPECT_EQ(b.m.sph.size(), 0u);
  }
  // a deck without the part
  auto r = build(R"(*KEYWORD
*CONTROL_TERMINATION
0.01
*DEFINE_SPH_MESH_BOX
       0.0       0.0       0.0       1.0       1.0       1.0
         3         1         1         1
*END
)");
  EXPECT_TRUE(r.has(Severity::Error, "IPID = 3")) << r.messages();
  // IDSEG: read, not simulated
  auto s = build(deck("*DEFINE_SPH_MESH_BOX\n       0.0       0.0       0.0       1.0       1.0       1.0\n"
                      "         7         2         1         1                   5       1.0\n"));
  ASSERT_FALSE(s.diag.has_errors()) << s.messages();
  EXPECT_EQ(s.m.sph.size(), 2u);
  EXPECT_TRUE(s.has(Severity::Warning, "IDSEG = 5")) << s.messages();
}
