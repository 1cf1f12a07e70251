// SPDX-License-Identifier: MIT
/// @file
/// @brief *INCLUDE_TRANSFORM with *DEFINE_TRANSFORMATION: ID offsets, unit factors, the
/// transformation of node coordinates, and the report of what is not transformed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "keyword/schema.hpp"
#include "model/builder.hpp"

using namespace pontoon;
namespace fs = std::filesystem;

namespace {

struct Dir {
  Dir() {
    std::string t = (fs::temp_directory_path() / "pontoon_it_XXXXXX").string();
    if (!mkdtemp(t.data())) throw std::runtime_error("mkdtemp");
    path = t;
  }
  ~Dir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream((fs::path(path) / name).string(), std::ios::binary) << text;
    return (fs::path(path) / name).string();
  }
  std::string path;
};

std::string all(const Diagnostics& d) {
  std::string s;
  for (const auto& x : d.items()) s += x.to_string() + "\n";
  return s;
}

const char* const kPart = R"(*NODE
       1             1.0             0.0             0.0
       2             1.0             2.0             0.0
*SET_NODE_LIST
         5
         1         2
*MAT_ELASTIC
         1   7.8e-09    2.1e05       0.3
*DEFINE_BOX
         4       0.0       1.0       0.0       1.0       0.0       1.0
)";

}  // namespace

TEST(IncludeTransform, OffsetsUnitsAndTransformation) {
  Dir dir;
  dir.write("part.k", kPart);
  const std::string deck = dir.write("deck.k", R"(*KEYWORD
*CONTROL_TERMINATION
1.0
*DEFINE_TRANSFORMATION
         9
ROTATE           0.0       0.0       1.0       0.0       0.0       0.0      90.0
TRANSL          10.0       0.0       0.0
*INCLUDE
part.k
*INCLUDE_TRANSFORM
part.k
       100         0         0        20        10         0        30
         0
    1000.0    1000.0    1000.0
         9
*END
)");
  Diagnostics d;
  keyword::Deck k = keyword::read_deck(deck, keyword::SchemaRegistry::builtin(), d);
  model::Model m = model::build_model(k, d);
  EXPECT_FALSE(d.has_errors()) << all(d);
  // The plain include is unchanged.
  const Index n1 = m.nodes.index.find(1);
  ASSERT_NE(n1, kInvalidIndex) << all(d);
  EXPECT_DOUBLE_EQ(m.nodes.x[n1][0], 1.0);
  // The transformed copy: IDs + IDNOFF, coordinates x FCTLEN, rotated 90 deg about z, moved 10 in x.
  const Index n101 = m.nodes.index.find(101), n102 = m.nodes.index.find(102);
  ASSERT_NE(n101, kInvalidIndex) << all(d);
  ASSERT_NE(n102, kInvalidIndex) << all(d);
  EXPECT_NEAR(m.nodes.x[n101][0], 10.0, 1e-9);
  EXPECT_NEAR(m.nodes.x[n101][1], 1000.0, 1e-9);
  EXPECT_NEAR(m.nodes.x[n102][0], 10.0 - 2000.0, 1e-9);
  EXPECT_NEAR(m.nodes.x[n102][1], 1000.0, 1e-9);
  // Set ID + IDSOFF, its members + IDNOFF.
  const Index s15 = m.node_set_index.find(15);
  ASSERT_NE(s15, kInvalidIndex) << all(d);
  ASSERT_EQ(m.node_sets[s15].nodes.size(), 2u);
  EXPECT_EQ(m.nodes.id[m.node_sets[s15].nodes[0]], 101);
  // Material ID + IDMOFF; RO x FCTMAS / FCTLEN^3, E x FCTMAS / (FCTLEN FCTTIM^2).
  const Index mat = m.material_index.find(21);
  ASSERT_NE(mat, kInvalidIndex) << all(d);
  EXPECT_NEAR(m.materials[mat].density, 7.8e-9 * 1000 / 1e9, 1e-27);
  // *DEFINE_BOX is offset and scaled, but a rotated box is no box: reported, not silent.
  EXPECT_NE(m.box_index.find(34), kInvalidIndex);
  bool told = false;
  for (const auto& x : d.items())
    told = told || (x.severity == Severity::Warning && x.keyword == "*INCLUDE_TRANSFORM" &&
                    x.message.find("*DEFINE_BOX") != std::string::npos && x.message.find("is not transformed by TRANID") != std::string::npos);
  EXPECT_TRUE(told) << all(d);
}

TEST(IncludeTransform, UnsupportedOptionAndMissingTransformation) {
  Dir dir;
  dir.write("part.k", kPart);
  const std::string deck = dir.write("deck.k", R"(*DEFINE_TRANSFORMATION
         9
MIRROR           0.0       0.0       1.0
*INCLUDE_TRANSFORM
part.k
         0
         0
         0
         9
*INCLUDE_TRANSFORM
part.k
         0
         0
         0
         8
)");
  Diagnostics d;
  keyword::read_deck(deck, keyword::SchemaRegistry::builtin(), d);
  bool mirror = false, missing = false;
  for (const auto& x : d.items()) {
    mirror = mirror || (x.severity == Severity::Error && x.message.find("MIRROR is not supported") != std::string::npos &&
                        x.loc.line == 3);
    missing = missing || (x.severity == Severity::Error && x.field == "TRANID" &&
                          x.message.find("*DEFINE_TRANSFORMATION 8 is not defined") != std::string::npos);
  }
  EXPECT_TRUE(mirror) << all(d);
  EXPECT_TRUE(missing) << all(d);
}
