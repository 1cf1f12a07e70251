<keyword name="*DATABASE_BINARY_D3DUMP" support="parsed">
  <doc>Restart dump every CYCL cycles (negative: every |CYCL| time units).</doc>
  <card name="1">
    <field name="CYCL" type="real" width="10" default="0.0"/>
    <unused width="30"/>
    <field name="NR" type="int" width="10"/>
  </card>
</keyword>
