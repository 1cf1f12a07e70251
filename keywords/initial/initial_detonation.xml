<keyword name="*INITIAL_DETONATION" support="parsed">
  <doc>Detonation point (X,Y,Z) and lighting time LT for high-explosive part or part set PID.</doc>
  <card name="1">
    <field name="PID" type="int" width="10"/>
    <field name="X" type="real" width="10" default="0.0"/>
    <field name="Y" type="real" width="10" default="0.0"/>
    <field name="Z" type="real" width="10" default="0.0"/>
    <field name="LT" type="real" width="10" default="0.0"/>
    <unused width="10"/>
    <field name="MMGSET" type="int" width="10" default="0"/>
  </card>
</keyword>
