<keyword name="*ICFD_CONTROL_TIME" support="parsed">
  <doc>ICFD end time, time step (0: automatic), CFL number and limits.</doc>
  <card name="1">
    <field name="TTM" type="real" width="10" default="1.0e28"/>
    <field name="DT" type="real" width="10" default="0.0"/>
    <field name="CFL" type="real" width="10" default="1.0"/>
    <field name="LCIDSF" type="int" width="10" default="0"/>
    <field name="DTMIN" type="real" width="10" default="0.0"/>
    <field name="DTMAX" type="real" width="10" default="0.0"/>
    <field name="DTINIT" type="real" width="10" default="0.0"/>
    <field name="TDEATH" type="real" width="10" default="1.0e28"/>
  </card>
</keyword>
