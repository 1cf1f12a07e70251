// SPDX-License-Identifier: MIT
/// @file
/// @brief Shared helpers of the keyword tests: temporary directories and a small schema set.
#pragma once
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "keyword/deck.hpp"
#include "keyword/schema.hpp"

namespace pontoon::keyword::test {

/// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "pontoon_kw_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }
  std::string file(const std::string& rel) const { return (std::filesystem::path(path_) / rel).string(); }
  std::string write(const std::string& rel, const std::string& text) const {
    std::string p = file(rel);
    std::filesystem::create_directories(std::filesystem::path(p).parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::string path_;
};

/// Layouts used by the reader and writer tests (independent of keywords/).
inline const char* kTestSchemas[][2] = {
    {"node/node.xml", R"xml(<keyword name="*NODE" support="simulated" id_pool="node">
  <repeat name="nodes"><card name="node">
    <field name="NID" type="int" width="8" required="true"/>
    <field name="X" type="real" width="16" default="0.0"/>
    <field name="Y" type="real" width="16" default="0.0"/>
    <field name="Z" type="real" width="16" default="0.0"/>
    <field name="TC" type="int" width="8" default="0" allowed="0 1 2 3 4 5 6 7"/>
    <field name="RC" type="int" width="8" default="0" allowed="0 1 2 3 4 5 6 7"/>
  </card></repeat>
</keyword>)xml"},
    {"element/element_solid.xml", R"xml(<keyword name="*ELEMENT_SOLID" support="simulated">
  <repeat name="elements"><card name="element">
    <field name="EID" type="int" width="8" required="true"/>
    <field name="PID" type="int" width="8" required="true"/>
    <field name="N1" type="int" width="8"/><field name="N2" type="int" width="8"/>
    <field name="N3" type="int" width="8"/><field name="N4" type="int" width="8"/>
    <field name="N5" type="int" width="8"/><field name="N6" type="int" width="8"/>
    <field name="N7" type="int" width="8"/><field name="N8" type="int" width="8"/>
  </card></repeat>
</keyword>)xml"},
    {"part/part.xml", R"xml(<keyword name="*PART" support="simulated">
  <option name="INERTIA"/>
  <repeat name="parts">
    <card name="heading" fixed_width="true"><field name="HEADING" type="string" width="70"/></card>
    <card name="1">
      <field name="PID" type="int" required="true"/><field name="SECID" type="int" required="true"/>
      <field name="MID" type="int" required="true"/><field name="EOSID" type="int" default="0"/>
      <field name="HGID" type="int" default="0"/><field name="GRAV" type="int" default="0"/>
      <field name="ADPOPT" type="int"/><field name="TMID" type="int" default="0"/>
    </card>
    <card name="inertia" when="OPTION(INERTIA)">
      <field name="XC"/><field name="YC"/><field name="ZC"/><field name="TM"/>
      <field name="IRCS" type="int" default="0"/>
    </card>
    <card name="inertia4" when="OPTION(INERTIA) and IRCS == 1"><field name="XL"/></card>
  </repeat>
</keyword>)xml"},
    {"section/section_shell.xml", R"xml(<keyword name="*SECTION_SHELL" support="simulated">
  <option name="TITLE"><card name="title" fixed_width="true"><field name="TITLE" type="string" width="80"/></card></option>
  <card name="1">
    <field name="SECID" type="int" required="true"/><field name="ELFORM" type="int" default="2"/>
    <field name="SHRF" type="real" default="1.0"/><field name="NIP" type="int" default="2"/>
  </card>
  <card name="2"><field name="T1" default="0.0"/><field name="T2" default="0.0"/><field name="T3"/><field name="T4"/></card>
  <card name="user" when="ELFORM in (101, 102) or abs(NIP) > 10"><field name="NIPP" type="int"/></card>
  <card name="3" optional="true"><field name="EXTRA" type="real" default="7.5"/><field name="NAME" type="string" default="NONE" allowed="NONE ABC"/></card>
</keyword>)xml"},
    {"mat/mat_009_null.xml", R"xml(<keyword name="*MAT_NULL" support="simulated">
  <alias name="*MAT_009"/>
  <option name="TITLE"><card name="title" fixed_width="true"><field name="TITLE" type="string" width="80"/></card></option>
  <card name="1">
    <field name="MID" type="int" required="true"/><field name="RO" type="real" required="true"/>
    <field name="PC" default="0.0"/><field name="MU" default="0.0"/>
  </card>
</keyword>)xml"},
    {"contact/contact_automatic_nodes_to_surface.xml", R"xml(<keyword name="*CONTACT_AUTOMATIC_NODES_TO_SURFACE">
  <option name="ID" order="1"><card name="id"><field name="CID" type="int"/><field name="HEADING" type="string" width="70"/></card></option>
  <option name="MPP" order="2"><card name="mpp1"><field name="IGNORE" type="int" default="0"/><field name="BCKT" type="int" default="200"/></card>
    <card name="mpp2" when="NEXT_LINE_STARTS_WITH('&amp;')"><unused width="1"/><field name="CHKSEGS" type="int" width="9"/><field name="PENSF" default="1.0"/></card></option>
  <card name="1"><field name="SURFA" type="int" required="true"/><field name="SURFB" type="int"/></card>
  <card name="2"><field name="FS" default="0.0"/><field name="FD" default="0.0"/></card>
  <card name="3"><field name="SFSA" default="1.0"/></card>
  <card name="A" optional="true"><field name="SOFT" type="int" default="0"/></card>
  <card name="B" optional="true"><field name="PENMAX" default="0.0"/></card>
</keyword>)xml"},
    {"set/set_node_list.xml", R"xml(<keyword name="*SET_NODE_LIST">
  <alias name="*SET_NODE"/>
  <option name="TITLE"><card name="title" fixed_width="true"><field name="TITLE" type="string" width="80"/></card></option>
  <card name="1"><field name="SID" type="int" required="true"/><field name="DA1" default="0.0"/>
    <field name="DA2" default="0.0"/><field name="DA3" default="0.0"/><field name="DA4" default="0.0"/>
    <field name="SOLVER" type="string" default="MECH" allowed="MECH CESE ICFD"/></card>
  <repeat name="nodes"><card name="nodes">
    <field name="NID1" type="int"/><field name="NID2" type="int"/><field name="NID3" type="int"/><field name="NID4" type="int"/>
    <field name="NID5" type="int"/><field name="NID6" type="int"/><field name="NID7" type="int"/><field name="NID8" type="int"/>
  </card></repeat>
</keyword>)xml"},
    {"define/define_curve.xml", R"xml(<keyword name="*DEFINE_CURVE">
  <option name="TITLE"><card name="title" fixed_width="true"><field name="TITLE" type="string" width="80"/></card></option>
  <card name="1"><field name="LCID" type="int" required="true"/><field name="SIDR" type="int" default="0"/>
    <field name="SFA" default="1.0"/><field name="SFO" default="1.0"/></card>
  <repeat name="points"><card name="point"><field name="A1" width="20" default="0.0"/><field name="O1" width="20" default="0.0"/></card></repeat>
</keyword>)xml"},
    {"control/control_termination.xml", R"xml(<keyword name="*CONTROL_TERMINATION" support="simulated">
  <card name="1"><field name="ENDTIM" default="0.0"/><field name="ENDCYC" type="int" default="0"/>
    <field name="DTMIN" default="0.0"/><field name="ENDENG"/><field name="ENDMAS"/><field name="NOSOL" type="int" default="0"/></card>
</keyword>)xml"},
    {"section/section_solid.xml", R"xml(<keyword name="*SECTION_SOLID" support="parsed">
  <card name="1"><field name="SECID" type="int" required="true"/><field name="ELFORM" type="int" default="1"/>
    <field name="AET" type="int" default="0"/><unused width="30"/><field name="COHOFF"/><field name="GASKETT"/></card>
</keyword>)xml"},
    {"boundary/boundary_spc_node.xml", R"xml(<keyword name="*BOUNDARY_SPC_NODE">
  <option name="ID"><card name="id"><field name="ID" type="int"/><field name="HEADING" type="string" width="70"/></card></option>
  <repeat name="nodes"><card name="node"><field name="NID" type="int" required="true"/><field name="CID" type="int" default="0"/>
    <field name="DOFX" type="int" default="0"/></card></repeat>
</keyword>)xml"},
    {"section/section_sph.xml", R"xml(<keyword name="*SECTION_SPH">
  <option name="ELLIPSE"/>
  <card name="1"><field name="SECID" type="int" required="true"/><field name="CSLH" default="1.2"/></card>
  <card name="2" when="OPTION(ELLIPSE)"><field name="HXCSLH"/></card>
</keyword>)xml"},
    {"database/database_glstat.xml", R"xml(<keyword name="*DATABASE_GLSTAT" support="ignored">
  <card name="1"><field name="DT"/><field name="BINARY" type="int" default="0"/></card>
</keyword>)xml"},
    {"hourglass/hourglass.xml", R"xml(<keyword name="*HOURGLASS" support="parsed">
  <card name="1"><field name="HGID" type="int"/><field name="IHQ" type="int" default="0"/></card>
</keyword>)xml"},
};

/// Writes kTestSchemas into a temporary directory and loads them.
class SchemaFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    for (auto& s : kTestSchemas) dir_.write(std::string("kw/") + s[0], s[1]);
    Diagnostics d;
    reg_ = SchemaRegistry::load(dir_.file("kw"), d);
    for (const auto& x : d.items()) ADD_FAILURE() << x.to_string();
  }
  /// Read `text` as file `name` (in the temp dir).
  Deck read(const std::string& text, Diagnostics& d, const std::string& name = "deck.k", ReadOptions o = {}) {
    return read_deck_text(text, dir_.file(name), reg_, d, o);
  }
  static std::string all(const Diagnostics& d) {
    std::string s;
    for (const auto& x : d.items()) s += x.to_string() + "\n";
    return s;
  }
  /// The first record with canonical name `kw`.
  static const Record* find(const Deck& deck, const std::string& kw) {
    for (const auto& r : deck.records)
      if (r.keyword() == kw) return &r;
    return nullptr;
  }
  TempDir dir_;
  SchemaRegistry reg_;
};

}  // namespace pontoon::keyword::test
