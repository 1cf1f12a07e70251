<keyword name="*DATABASE_BINARY_D3PLOT" support="simulated">
  <doc>d3plot output interval DT, or NPLTC states over the run. Card 2 (curve use and filtering) may be omitted.</doc>
  <card name="1">
    <field name="DT" type="real" width="10" default="0.0"/>
    <field name="LCDT" type="int" width="10" default="0" support="ignored" doc="output interval curve: not simulated (DT or NPLTC is used)"/>
    <field name="BEAM" type="int" width="10" default="0" allowed="0 1 2" doc="beam output: no beams are simulated, so every value gives the same result"/>
    <field name="NPLTC" type="int" width="10" default="0"/>
    <field name="PSETID" type="int" width="10" default="0" support="ignored" doc="part set of the output: every part is written"/>
  </card>
  <card name="2" optional="true">
    <field name="IOOPT" type="int" width="10" default="1" allowed="0 1 2 3" doc="acts with LCDT only (0 means 1)" simulated="0 1"/>
    <field name="RATE" type="real" width="10" support="ignored"/>
    <field name="CUTOFF" type="real" width="10" support="ignored"/>
    <field name="WINDOW" type="real" width="10" support="ignored"/>
    <field name="TYPE" type="int" width="10" default="0" allowed="0 1 2" support="ignored"/>
    <field name="PSET" type="int" width="10" default="0" support="ignored"/>
  </card>
</keyword>
