// SPDX-License-Identifier: MIT
/// @file
/// @brief Compatibility with decks from the field: *PARAMETER_DUPLICATION, one ID card per
/// prescribed motion, *MAT_NULL PC > 0, 2-D shell sections without thickness.
#include <gtest/gtest.h>

#include <string>

#include "test_helpers.hpp"

using namespace pontoon;
using pontoon::test::build;
using pontoon::test::kTermination;

namespace {

/// The value of parameter `name` after reading `text` (NaN if absent), and the diagnostics.
double param(const test::Built& b, const std::string& name) {
  auto it = b.deck.parameters.find(name);
  return it == b.deck.parameters.end() ? std::nan("") : it->second.number;
}

}  // namespace

// LS-DYNA's default (no *PARAMETER_DUPLICATION, or DFLAG 1): warn and keep the first definition.
TEST(Compat, DuplicateParameterKeepsFirstAndWarns) {
  auto b = build("*PARAMETER\nRa        1.0\n*PARAMETER\nRa        2.0\n");
  EXPECT_EQ(param(b, "a"), 1.0) << b.messages();
  const Diagnostic* w = b.find("parameter a is defined again (first at deck.k:2)");
  ASSERT_NE(w, nullptr) << b.messages();
  EXPECT_EQ(w->severity, Severity::Warning);
  EXPECT_EQ(w->loc.line, 4);
  EXPECT_EQ(w->keyword, "*PARAMETER");
  EXPECT_EQ(w->field, "PRMR1");
  EXPECT_NE(w->message.find("the first definition is used"), std::string::npos) << w->message;
}

// DFLAG 2: warn, take the new; 3: error; 4: take the new silently; 5: keep the first silently.
TEST(Compat, ParameterDuplicationFlags) {
  const char* dup = "*PARAMETER\nRa        1.0\n*PARAMETER_EXPRESSION\nRa        1.0+1.0\n";
  auto two = build(std::string("*PARAMETER_DUPLICATION\n         2\n") + dup);
  EXPECT_EQ(param(two, "a"), 2.0) << two.messages();
  EXPECT_TRUE(two.has(Severity::Warning, "the new definition is used")) << two.messages();
  auto three = build(std::string("*PARAMETER_DUPLICATION\n         3\n") + dup);
  const Diagnostic* e = three.find("DFLAG = 3 makes this an error");
  ASSERT_NE(e, nullptr) << three.messages();
  EXPECT_EQ(e->severity, Severity::Error);
  EXPECT_EQ(e->keyword, "*PARAMETER_EXPRESSION");
  EXPECT_EQ(e->loc.line, 6);
  auto four = build(std::string("*PARAMETER_DUPLICATION\n         4\n") + dup);
  EXPECT_EQ(param(four, "a"), 2.0);
  EXPECT_EQ(four.count("defined again"), 0u) << four.messages();
  auto five = build(std::string("*PARAMETER_DUPLICATION\n         5\n") + dup);
  EXPECT_EQ(param(five, "a"), 1.0);
  EXPECT_EQ(five.count("defined again"), 0u) << five.messages();
  auto bad = build(std::string("*PARAMETER_DUPLICATION\n         7\n") + dup);
  EXPECT_TRUE(bad.has(Severity::Error, "field DFLAG: '7' is not 1")) << bad.messages();
}

// The value used by fields is the one kept.
TEST(Compat, KeptParameterIsTheOneSubstituted) {
  auto b = build(std::string("*PARAMETER\nRend      0.5\nRend      9.0\n") + "*CONTROL_TERMINATION\n&end\n");
  EXPECT_DOUBLE_EQ(b.m.termination.endtim, 0.5) << b.messages();
}

// *BOUNDARY_PRESCRIBED_MOTION_SET_ID: an ID card before every motion entry.
TEST(Compat, PrescribedMotionIdCardPerEntry) {
  auto b = build(std::string(kTermination) + R"(*NODE
1,0,0,0
2,1,0,0
*SET_NODE_LIST
7
1,2
*DEFINE_CURVE
3
0.0,1.0
1.0,1.0
*BOUNDARY_PRESCRIBED_MOTION_SET_ID
        11first motion
         7         1         0         3
        12second motion
         7         2         0         3       2.0
*BOUNDARY_PRESCRIBED_MOTION_NODE_ID
        21
         1         3         0         3
        22
         2         3         0         3
)");
  EXPECT_FALSE(b.diag.has_errors()) << b.messages();
  EXPECT_FALSE(b.has(Severity::Warning, "ignored")) << b.messages();
  ASSERT_EQ(b.m.prescribed_motions.size(), 4u) << b.messages();
  EXPECT_EQ(b.m.prescribed_motions[0].dof, 1);
  EXPECT_EQ(b.m.prescribed_motions[1].dof, 2);
  EXPECT_DOUBLE_EQ(b.m.prescribed_motions[1].sf, 2.0);
  EXPECT_EQ(b.m.prescribed_motions[2].dof, 3);
  EXPECT_EQ(b.m.prescribed_motions[3].index, 1);
}

// *MAT_NULL PC > 0: accepted (a warning) and read as the tension cutoff -PC.
TEST(Compat, MatNullPositivePressureCutoff) {
  auto b = build(std::string(kTermination) + "*MAT_NULL\n1,1000.0,10.0,0.001\n");
  EXPECT_FALSE(b.diag.has_errors()) << b.messages();
  const Diagnostic* w = b.find("PC = 10 is positive");
  ASSERT_NE(w, nullptr) << b.messages();
  EXPECT_EQ(w->severity, Severity::Warning);
  EXPECT_EQ(w->field, "PC");
  ASSERT_EQ(b.m.materials.size(), 1u);
}

// 2-D shells (ELFORM 13 plane strain, 14/15 axisymmetric) need no thickness; ELFORM 2 does.
TEST(Compat, TwoDimensionalShellsNeedNoThickness) {
  const std::string base = std::string(kTermination) + R"(*NODE
1,0,0,0
2,1,0,0
3,1,1,0
4,0,1,0
*ELEMENT_SHELL
1,1,1,2,3,4
*PART
p
1,1,1
*MAT_ELASTIC
1,7800.0,2.1e11,0.3
*SECTION_SHELL
)";
  for (int ef : {13, 14, 15}) {
    auto b = build(base + "1," + std::to_string(ef) + "\n0.0\n");
    EXPECT_FALSE(b.has(Severity::Error, "have no thickness")) << "ELFORM " << ef << "\n" << b.messages();
  }
  auto b = build(base + "1,2\n0.0\n");
  EXPECT_TRUE(b.has(Severity::Error, "have no thickness")) << b.messages();
}
