// SPDX-License-Identifier: MIT
/// @file
/// @brief Loading XML schemas, reporting their errors, and resolving keyword names.
#include <gtest/gtest.h>

#include "keyword/predicate.hpp"
#include "test_util.hpp"

using namespace pontoon;
using namespace pontoon::keyword;
using namespace pontoon::keyword::test;

using SchemaTest = SchemaFixture;

TEST_F(SchemaTest, LoadsLayouts) {
  const KeywordSchema* n = reg_.find("*NODE");
  ASSERT_TRUE(n);
  EXPECT_EQ(n->family, "NODE");
  EXPECT_EQ(n->support, Support::Simulated);
  EXPECT_EQ(n->id_pool, "node");
  ASSERT_EQ(n->groups.size(), 1u);
  EXPECT_TRUE(n->groups[0].repeat);
  const auto& f = n->groups[0].cards[0].fields;
  ASSERT_EQ(f.size(), 6u);
  EXPECT_EQ(f[0].name, "NID");
  EXPECT_EQ(f[0].type, FieldType::Int);
  EXPECT_EQ(f[0].width, 8);
  EXPECT_TRUE(f[0].required);
  EXPECT_EQ(f[1].width, 16);
  EXPECT_EQ(f[1].default_number, 0.0);
  EXPECT_EQ(f[4].allowed.size(), 8u);
  EXPECT_NE(n->source_file.find("node.xml"), std::string::npos);

  const KeywordSchema* s = reg_.find("*SECTION_SOLID");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->support, Support::Parsed);
  EXPECT_TRUE(s->groups[0].cards[0].fields[3].unused);
  EXPECT_EQ(s->groups[0].cards[0].fields[3].width, 30);

  const KeywordSchema* sh = reg_.find("*SECTION_SHELL");
  ASSERT_TRUE(sh);
  ASSERT_EQ(sh->options.size(), 1u);
  EXPECT_EQ(sh->options[0].cards[0].fields[0].width, 80);
  EXPECT_TRUE(sh->options[0].cards[0].fixed_width);
  EXPECT_TRUE(sh->groups[2].cards[0].when);
  EXPECT_EQ(sh->groups[2].cards[0].when_text, "ELFORM in (101, 102) or abs(NIP) > 10");
  EXPECT_TRUE(sh->groups[3].cards[0].optional);
  EXPECT_EQ(sh->groups[3].cards[0].fields[1].default_text, std::string("NONE"));
  EXPECT_EQ(reg_.find("*MAT_009"), reg_.find("*MAT_NULL"));
  EXPECT_EQ(to_string(FieldType::Int), std::string("int"));
  EXPECT_EQ(to_string(Support::Ignored), std::string("ignored"));
}

TEST_F(SchemaTest, ResolveOptions) {
  std::vector<std::string> o;
  const KeywordSchema* k = reg_.resolve("*MAT_009_TITLE", o);
  ASSERT_TRUE(k);
  EXPECT_EQ(k->name, "*MAT_NULL");
  EXPECT_EQ(o, std::vector<std::string>{"TITLE"});

  k = reg_.resolve("*SET_NODE_LIST_TITLE", o);
  ASSERT_TRUE(k);
  EXPECT_EQ(k->name, "*SET_NODE_LIST");
  EXPECT_EQ(o, std::vector<std::string>{"TITLE"});
  k = reg_.resolve("*SET_NODE_TITLE", o);
  ASSERT_TRUE(k);
  EXPECT_EQ(k->name, "*SET_NODE_LIST");

  k = reg_.resolve("*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID", o);
  ASSERT_TRUE(k);
  EXPECT_EQ(o, std::vector<std::string>{"ID"});
  k = reg_.resolve("*CONTACT_AUTOMATIC_NODES_TO_SURFACE_MPP_ID", o);
  ASSERT_TRUE(k);
  EXPECT_EQ(o, (std::vector<std::string>{"MPP", "ID"}));
  // _TITLE means _ID for a keyword with an ID option and no TITLE option.
  k = reg_.resolve("*CONTACT_AUTOMATIC_NODES_TO_SURFACE_TITLE", o);
  ASSERT_TRUE(k);
  EXPECT_EQ(o, std::vector<std::string>{"ID"});
  k = reg_.resolve("*BOUNDARY_SPC_NODE_TITLE", o);
  ASSERT_TRUE(k);
  EXPECT_EQ(o, std::vector<std::string>{"ID"});

  k = reg_.resolve("*SECTION_SHELL_TITLE", o);
  ASSERT_TRUE(k);
  EXPECT_EQ(k->name, "*SECTION_SHELL");
  k = reg_.resolve("*NODE", o);
  ASSERT_TRUE(k);
  EXPECT_TRUE(o.empty());

  EXPECT_FALSE(reg_.resolve("*NODE_TITLE", o));
  EXPECT_FALSE(reg_.resolve("*SECTION_SHELL_XYZ", o));
  EXPECT_FALSE(reg_.resolve("*SECTION_SHELL_", o));
  EXPECT_FALSE(reg_.resolve("*UNKNOWN", o));
  EXPECT_FALSE(reg_.resolve("*", o));
  EXPECT_FALSE(reg_.resolve("", o));
}

TEST(SchemaErrors, ReportedWithXmlFileName) {
  TempDir d;
  d.write("a/bad_xml.xml", "<keyword name=\"*A\"><card>\n<field name=\"X\"\n</keyword>");
  d.write("a/bad_type.xml", "<keyword name=\"*B\">\n<card name=\"1\">\n<field name=\"X\" type=\"float64\"/></card></keyword>");
  d.write("a/bad_when.xml",
          "<keyword name=\"*C\"><card name=\"1\"><field name=\"X\"/></card>\n"
          "<card name=\"2\" when=\"X ==\"><field name=\"Y\"/></card></keyword>");
  d.write("a/bad_ref.xml",
          "<keyword name=\"*D\"><card name=\"1\"><field name=\"X\"/></card>\n"
          "<card name=\"2\" when=\"Z == 1 or OPTION(FOO)\"><field name=\"Y\"/></card></keyword>");
  d.write("a/bad_default.xml", "<keyword name=\"*E\"><card><field name=\"X\" type=\"int\" default=\"abc\"/></card></keyword>");
  d.write("a/bad_root.xml", "<kw name=\"*F\"/>");
  d.write("a/dup1.xml", "<keyword name=\"*G\"><card><field name=\"X\"/></card></keyword>");
  d.write("a/dup2.xml", "<keyword name=\"*G\"><card><field name=\"X\"/></card></keyword>");
  d.write("a/bad_name.xml", "<keyword name=\"H\"><card><field name=\"X\"/></card></keyword>");
  d.write("a/bad_elem.xml", "<keyword name=\"*I\"><cards/></keyword>");
  d.write("a/bad_width.xml", "<keyword name=\"*J\"><card><field name=\"X\" width=\"-3\"/></card></keyword>");
  Diagnostics diag;
  SchemaRegistry reg = SchemaRegistry::load(d.path(), diag);
  auto has = [&](const std::string& file, const std::string& text, int line = -1) {
    for (const auto& x : diag.items())
      if (x.loc.file.find(file) != std::string::npos && x.message.find(text) != std::string::npos &&
          (line < 0 || x.loc.line == line))
        return true;
    return false;
  };
  std::string all;
  for (const auto& x : diag.items()) all += x.to_string() + "\n";
  EXPECT_TRUE(has("bad_xml.xml", "XML error")) << all;
  EXPECT_TRUE(has("bad_type.xml", "unknown type", 3)) << all;
  EXPECT_TRUE(has("bad_when.xml", "bad condition", 2)) << all;
  EXPECT_TRUE(has("bad_ref.xml", "unknown field Z")) << all;
  EXPECT_TRUE(has("bad_ref.xml", "unknown option FOO")) << all;
  EXPECT_TRUE(has("bad_default.xml", "not a number")) << all;
  EXPECT_TRUE(has("bad_root.xml", "root element")) << all;
  EXPECT_TRUE(has("dup2.xml", "already defined in")) << all;
  EXPECT_TRUE(has("bad_name.xml", "must start with '*'")) << all;
  EXPECT_TRUE(has("bad_elem.xml", "unexpected element <cards>")) << all;
  EXPECT_TRUE(has("bad_width.xml", "bad width")) << all;
  EXPECT_TRUE(diag.has_errors());

  Diagnostics d2;
  SchemaRegistry::load(d.file("does_not_exist"), d2);
  EXPECT_TRUE(d2.has_errors());
}

TEST(SchemaDir, EnvironmentOverride) {
  const char* old = std::getenv("PONTOON_KEYWORDS");
  std::string saved = old ? old : "";
  setenv("PONTOON_KEYWORDS", "/some/where", 1);
  EXPECT_EQ(SchemaRegistry::default_dir(), "/some/where");
  if (old) setenv("PONTOON_KEYWORDS", saved.c_str(), 1);
  else unsetenv("PONTOON_KEYWORDS");
  EXPECT_FALSE(SchemaRegistry::default_dir().empty());
}
