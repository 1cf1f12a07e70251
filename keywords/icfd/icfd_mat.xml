<keyword name="*ICFD_MAT" support="parsed" id_pool="icfd_material">
  <doc>ICFD fluid material: flag (0 vacuum, 1 incompressible), density, viscosity, surface tension.</doc>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="FLG" type="int" width="10" default="1"/>
    <field name="RO" type="real" width="10" default="0.0"/>
    <field name="VIS" type="real" width="10" default="0.0"/>
    <field name="ST" type="real" width="10" default="0.0"/>
    <field name="STSFLCID" type="int" width="10" default="0"/>
    <field name="CA" type="real" width="10" default="0.0"/>
  </card>
  <card name="2" optional="true">
    <field name="NNMOID" type="int" width="10" default="0"/>
    <field name="PMMOID" type="int" width="10" default="0"/>
    <unused width="10"/>
    <field name="HC" type="real" width="10"/>
    <field name="TC" type="real" width="10"/>
    <field name="BETA" type="real" width="10"/>
    <field name="PRT" type="real" width="10"/>
  </card>
</keyword>
