// SPDX-License-Identifier: MIT
/// @file
/// @brief Bounded input: IDs near the ends of the 64-bit range and very large generated counts
/// end in a located error (or build correctly), never in a crash, a hang or bad_alloc.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "test_helpers.hpp"

using namespace pontoon;
using pontoon::test::build;
using pontoon::test::kTermination;

namespace {

const char* const kFluid = R"(*CONTROL_SPH
1,,1.0e20,3
*SECTION_SPH
1
*MAT_NULL
1,1000.0,-10.0,0.001
*EOS_GRUNEISEN
1,1480.0,1.92,0.0,0.0,0.1
1.0
*PART
water
1,1,1,1
)";

/// Sets an environment variable for the scope of a test.
struct EnvVar {
  EnvVar(const char* n, const char* v) : name(n) { setenv(n, v, 1); }
  ~EnvVar() { unsetenv(name); }
  const char* name;
};

}  // namespace

// A node ID span that overflows 64 bits (-9.2e18 .. 9.2e18) builds the node lookup safely and
// every reference still resolves.
TEST(BoundedInput, NodeIdSpanNearInt64Limits) {
  auto b = build(std::string(kTermination) + R"(*NODE
-9223372036854775807,0,0,0
9223372036854775807,1,0,0
3,1,1,0
*SET_NODE_LIST
1
-9223372036854775807,9223372036854775807,3
)");
  EXPECT_FALSE(b.diag.has_errors()) << b.messages();
  ASSERT_EQ(b.m.node_sets.size(), 1u);
  ASSERT_EQ(b.m.node_sets[0].nodes.size(), 3u);
  EXPECT_EQ(b.m.nodes.id[b.m.node_sets[0].nodes[0]], -9223372036854775807LL);
  EXPECT_EQ(b.m.nodes.id[b.m.node_sets[0].nodes[1]], 9223372036854775807LL);
}

// A compact node table (IDs 1..3) asked for IDs far outside it: "not defined", no wrap-around.
TEST(BoundedInput, NodeLookupOutsideCompactTable) {
  auto b = build(std::string(kTermination) + R"(*NODE
1,0,0,0
2,1,0,0
3,1,1,0
*SET_NODE_LIST
1
-9223372036854775807,9223372036854775807
)");
  EXPECT_TRUE(b.has(Severity::Error, "-9223372036854775807 is not defined")) << b.messages();
  EXPECT_TRUE(b.has(Severity::Error, "9223372036854775807 is not defined")) << b.messages();
}

// A node ID of INT64_MAX leaves no ID for generated particles: a located error, no wrap.
TEST(BoundedInput, GeneratedIdsPastInt64Max) {
  auto b = build(std::string(kTermination) + kFluid + R"(*NODE
9223372036854775807,5,5,5
*DEFINE_SPH_MESH_BOX
       0.0       0.0       0.0       1.0       1.0       1.0
         1         2         2         2
)");
  ASSERT_TRUE(b.diag.has_errors()) << b.messages();
  const Diagnostic* d = b.find("*DEFINE_SPH_MESH_BOX");
  ASSERT_NE(d, nullptr) << b.messages();
  EXPECT_EQ(d->severity, Severity::Error);
  EXPECT_EQ(d->loc.file, "deck.k");
  EXPECT_GT(d->loc.line, 0);
  for (auto id : b.m.sph.id) EXPECT_GT(id, 0) << "a generated ID wrapped";
}

// Generate ranges that end at INT64_MAX terminate (the loop counter cannot wrap).
TEST(BoundedInput, GenerateRangesUpToInt64Max) {
  auto b = build(std::string(kTermination) + kFluid + R"(*NODE
9223372036854775805,0,0,0
9223372036854775806,1,0,0
9223372036854775807,2,0,0
*ELEMENT_SPH
9223372036854775805,1,0.001,9223372036854775807
*SET_NODE_LIST_GENERATE
1
9223372036854775804,9223372036854775807
)");
  EXPECT_FALSE(b.diag.has_errors()) << b.messages();
  EXPECT_EQ(b.m.sph.id.size(), 3u);
  ASSERT_EQ(b.m.node_sets.size(), 1u);
  EXPECT_EQ(b.m.node_sets[0].nodes.size(), 3u);
}

// A NID..NEND range wider than the limit, and a mesh box with more cells than the limit: a
// located error naming the limit and how to change it, no allocation.
TEST(BoundedInput, GeneratedCountsAgainstLimit) {
  auto b = build(std::string(kTermination) + kFluid + R"(*NODE
1,0,0,0
*ELEMENT_SPH
1,1,0.001,9223372036854775807
)");
  const Diagnostic* d = b.find("more than the limit of");
  ASSERT_NE(d, nullptr) << b.messages();
  EXPECT_EQ(d->severity, Severity::Error);
  EXPECT_EQ(d->loc.line, 18);
  EXPECT_EQ(d->keyword, "*ELEMENT_SPH");
  EXPECT_EQ(d->field, "NEND");
  EXPECT_NE(d->message.find("PONTOON_MAX_ITEMS"), std::string::npos);
  EXPECT_TRUE(b.m.sph.id.empty());

  auto c = build(std::string(kTermination) + kFluid + R"(*DEFINE_SPH_MESH_BOX
       0.0       0.0       0.0       1.0       1.0       1.0
         1       500       500       400
)");
  d = c.find("more than the limit of");
  ASSERT_NE(d, nullptr) << c.messages();
  EXPECT_EQ(d->keyword, "*DEFINE_SPH_MESH_BOX");
  EXPECT_TRUE(c.m.sph.id.empty());
}

// PONTOON_MAX_ITEMS lowers (or raises) the limit.
TEST(BoundedInput, LimitFromEnvironment) {
  EnvVar env("PONTOON_MAX_ITEMS", "5");
  auto b = build(std::string(kTermination) + kFluid + R"(*NODE
1,0,0,0
*DEFINE_SPH_MESH_BOX
       0.0       0.0       0.0       1.0       1.0       1.0
         1         2         2         2
)");
  EXPECT_TRUE(b.has(Severity::Error, "8 particles is more than the limit of 5")) << b.messages();
}
