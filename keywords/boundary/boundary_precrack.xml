<keyword name="*BOUNDARY_PRECRACK" support="parsed">
  <doc>Initial crack for XFEM shells: part, crack type and NP points, one per line.</doc>
  <card name="1">
    <field name="PID" type="int" width="10"/>
    <field name="CTYPE" type="int" width="10" default="1"/>
    <field name="NP" type="int" width="10"/>
  </card>
  <repeat name="points">
    <card name="point">
      <field name="X" type="real" width="10"/>
      <field name="Y" type="real" width="10"/>
      <field name="Z" type="real" width="10"/>
    </card>
  </repeat>
</keyword>
