<keyword name="*SECTION_TSHELL" support="parsed" id_pool="section">
  <doc>Thick shell section; ICOMP=1 adds material angles, eight per line.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="SECID" type="int" width="10" required="true"/>
    <field name="ELFORM" type="int" width="10" default="1"/>
    <field name="SHRF" type="real" width="10" default="1.0"/>
    <field name="NIP" type="real" width="10" default="2.0"/>
    <field name="PROPT" type="real" width="10" default="1.0"/>
    <field name="QR/IRID" type="real" width="10" default="0.0"/>
    <field name="ICOMP" type="int" width="10" default="0" allowed="0 1"/>
    <field name="TSHEAR" type="int" width="10" default="0"/>
  </card>
  <card name="angles1" when="ICOMP == 1">
    <field name="B1" type="real" width="10"/>
    <field name="B2" type="real" width="10"/>
    <field name="B3" type="real" width="10"/>
    <field name="B4" type="real" width="10"/>
    <field name="B5" type="real" width="10"/>
    <field name="B6" type="real" width="10"/>
    <field name="B7" type="real" width="10"/>
    <field name="B8" type="real" width="10"/>
  </card>
  <card name="angles2" when="ICOMP == 1 and NIP &gt; 8">
    <field name="B9" type="real" width="10"/>
    <field name="B10" type="real" width="10"/>
    <field name="B11" type="real" width="10"/>
    <field name="B12" type="real" width="10"/>
    <field name="B13" type="real" width="10"/>
    <field name="B14" type="real" width="10"/>
    <field name="B15" type="real" width="10"/>
    <field name="B16" type="real" width="10"/>
  </card>
</keyword>
