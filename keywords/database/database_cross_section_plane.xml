<keyword name="*DATABASE_CROSS_SECTION_PLANE" support="parsed">
  <doc>Cross section for secforc by a plane (point and normal head) and optional finite extent.</doc>
  <option name="ID">
    <card name="id">
      <field name="CSID" type="int" width="10"/>
      <field name="HEADING" type="string" width="70"/>
    </card>
  </option>
  <card name="1">
    <field name="PSID" type="int" width="10" default="0"/>
    <field name="XCT" type="real" width="10" default="0.0"/>
    <field name="YCT" type="real" width="10" default="0.0"/>
    <field name="ZCT" type="real" width="10" default="0.0"/>
    <field name="XCH" type="real" width="10" default="0.0"/>
    <field name="YCH" type="real" width="10" default="0.0"/>
    <field name="ZCH" type="real" width="10" default="0.0"/>
    <field name="RADIUS" type="real" width="10" default="0.0"/>
  </card>
  <card name="2" optional="true">
    <field name="XHEV" type="real" width="10" default="0.0"/>
    <field name="YHEV" type="real" width="10" default="0.0"/>
    <field name="ZHEV" type="real" width="10" default="0.0"/>
    <field name="LENL" type="real" width="10"/>
    <field name="LENM" type="real" width="10"/>
    <field name="ID" type="int" width="10"/>
    <field name="ITYPE" type="int" width="10" default="0"/>
  </card>
</keyword>
