<keyword name="*SECTION_SOLID" support="simulated" id_pool="section">
  <doc>Solid element section. ELFORM 1 is the default constant-stress hexahedron. For user elements (ELFORM 101-105) the integration-point and property lines that follow card 2 depend on NIP and LMC and are not modelled.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <option name="EFG" support="ignored"/>
  <option name="SPG" support="ignored"/>
  <option name="MISC" support="ignored"/>
  <card name="1">
    <field name="SECID" type="int" width="10" required="true"/>
    <field name="ELFORM" type="int" width="10" default="1" doc="deformable solids: 1 and 2 (any other value is an error); rigid solids: every value gives the same result"/>
    <field name="AET" type="int" width="10" default="0" support="ignored"/>
    <unused width="30"/>
    <field name="COHOFF" type="real" width="10" support="ignored"/>
    <field name="GASKETT" type="real" width="10" support="ignored"/>
  </card>
  <card name="user" when="ELFORM in (101, 102, 103, 104, 105)">
    <field name="NIP" type="int" width="10" default="0"/>
    <field name="NXDOF" type="int" width="10" default="0"/>
    <field name="IHGF" type="int" width="10" default="0"/>
    <field name="ITAJ" type="int" width="10" default="0"/>
    <field name="LMC" type="int" width="10" default="0"/>
    <field name="NHSV" type="int" width="10" default="0"/>
    <field name="XNOD" type="int" width="10" default="0"/>
  </card>
</keyword>
