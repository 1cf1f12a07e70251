<keyword name="*DATABASE_BINARY_D3THDT" support="parsed">
  <doc>Time-history binary database (d3thdt) interval; same cards as *DATABASE_BINARY_D3PLOT.</doc>
  <card name="1">
    <field name="DT" type="real" width="10" default="0.0"/>
    <field name="LCDT" type="int" width="10" default="0"/>
    <field name="BEAM" type="int" width="10" default="0" allowed="0 1 2"/>
    <field name="NPLTC" type="int" width="10" default="0"/>
    <field name="PSETID" type="int" width="10" default="0"/>
  </card>
  <card name="2" optional="true">
    <field name="IOOPT" type="int" width="10" default="1" allowed="0 1 2 3" doc="0 means 1"/>
    <field name="RATE" type="real" width="10"/>
    <field name="CUTOFF" type="real" width="10"/>
    <field name="WINDOW" type="real" width="10"/>
    <field name="TYPE" type="int" width="10" default="0" allowed="0 1 2"/>
    <field name="PSET" type="int" width="10" default="0"/>
  </card>
</keyword>
