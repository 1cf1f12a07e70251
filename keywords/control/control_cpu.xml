<keyword name="*CONTROL_CPU" support="parsed">
  <doc>CPU time limit (0: none) and glstat CPU output flag.</doc>
  <card name="1">
    <field name="CPUTIM" type="real" width="10" default="0.0"/>
    <field name="IGLST" type="int" width="10" default="0"/>
  </card>
</keyword>
