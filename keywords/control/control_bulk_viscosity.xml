<keyword name="*CONTROL_BULK_VISCOSITY" support="simulated">
  <doc>Default artificial bulk viscosity.</doc>
  <card name="1">
    <field name="Q1" type="real" width="10" default="1.5"/>
    <field name="Q2" type="real" width="10" default="0.06"/>
    <field name="TYPE" type="int" width="10" default="1" allowed="0 1 -1 -2 2" simulated="0 1" doc="1 (solids); the shell and beam variants are not simulated"/>
    <field name="BTYPE" type="int" width="10" default="0" support="ignored"/>
    <field name="TSTYPE" type="int" width="10" default="0" support="ignored"/>
  </card>
</keyword>
