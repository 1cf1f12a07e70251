<keyword name="*CONTROL_SOLID" support="parsed">
  <doc>Solid element controls (sorting, tetrahedron integration, cohesive options). Card 2 holds ten 8-wide permutation flags PM1-PM10; both later cards may be omitted.</doc>
  <card name="1">
    <field name="ESORT" type="int" width="10" default="0"/>
    <field name="FMATRX" type="int" width="10" default="0"/>
    <field name="NIPTETS" type="int" width="10" default="4"/>
    <field name="SWLOCL" type="int" width="10" default="1"/>
    <field name="PSFAIL" type="int" width="10" default="0"/>
    <field name="T10JTOL" type="real" width="10" default="0.0"/>
    <field name="ICOH" type="int" width="10" default="0"/>
    <field name="TET13K" type="int" width="10" default="0"/>
  </card>
  <card name="2" optional="true">
    <field name="PM1" type="int" width="8"/>
    <field name="PM2" type="int" width="8"/>
    <field name="PM3" type="int" width="8"/>
    <field name="PM4" type="int" width="8"/>
    <field name="PM5" type="int" width="8"/>
    <field name="PM6" type="int" width="8"/>
    <field name="PM7" type="int" width="8"/>
    <field name="PM8" type="int" width="8"/>
    <field name="PM9" type="int" width="8"/>
    <field name="PM10" type="int" width="8"/>
  </card>
  <card name="3" optional="true">
    <field name="TET13V" type="int" width="10" default="0"/>
    <field name="RINRT" type="int" width="10" default="0"/>
    <field name="COHEQC" type="int" width="10" default="0"/>
  </card>
</keyword>
