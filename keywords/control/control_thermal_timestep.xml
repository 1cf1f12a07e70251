<keyword name="*CONTROL_THERMAL_TIMESTEP" support="parsed">
  <doc>Thermal time step: fixed (TS 0) or variable (1) with bounds and temperature-change target.</doc>
  <card name="1">
    <field name="TS" type="int" width="10" default="0"/>
    <field name="TIP" type="real" width="10" default="0.5"/>
    <field name="ITS" type="real" width="10"/>
    <field name="TMIN" type="real" width="10"/>
    <field name="TMAX" type="real" width="10"/>
    <field name="DTEMP" type="real" width="10" default="1.0"/>
    <field name="TSCP" type="real" width="10" default="0.5"/>
    <field name="LCTS" type="int" width="10"/>
  </card>
</keyword>
