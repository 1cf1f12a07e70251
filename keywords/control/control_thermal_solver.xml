<keyword name="*CONTROL_THERMAL_SOLVER" support="parsed">
  <doc>Thermal solver type and convergence; cards 2 and 3 may be omitted.</doc>
  <card name="1">
    <field name="ATYPE" type="int" width="10" default="0"/>
    <field name="PTYPE" type="int" width="10" default="0"/>
    <field name="SOLVER" type="int" width="10" default="11"/>
    <unused width="10"/>
    <field name="GPT" type="int" width="10" default="8"/>
    <field name="EQHEAT" type="real" width="10" default="1.0"/>
    <field name="FWORK" type="real" width="10" default="1.0"/>
    <field name="SBC" type="real" width="10" default="0.0"/>
  </card>
  <card name="2" optional="true">
    <field name="MSGLVL" type="int" width="10" default="0"/>
    <field name="MAXITR" type="int" width="10" default="500"/>
    <field name="ABSTOL" type="real" width="10" default="1.0e-10"/>
    <field name="RELTOL" type="real" width="10" default="1.0e-6"/>
    <field name="OMEGA" type="real" width="10" default="0.0"/>
    <unused width="20"/>
    <field name="TSF" type="real" width="10" default="1.0"/>
  </card>
  <card name="3" optional="true">
    <field name="MXDMP" type="int" width="10" default="0"/>
    <field name="DTVF" type="real" width="10" default="0.0"/>
    <field name="VARDEN" type="int" width="10" default="0"/>
    <unused width="10"/>
    <field name="NCYCL" type="int" width="10" default="1"/>
  </card>
</keyword>
