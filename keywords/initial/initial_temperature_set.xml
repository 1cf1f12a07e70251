<keyword name="*INITIAL_TEMPERATURE_SET" support="parsed">
  <doc>Initial temperature of node sets (0: all nodes).</doc>
  <repeat name="temperatures">
    <card name="1">
      <field name="NSID" type="int" width="10" default="0"/>
      <field name="TEMP" type="real" width="10" default="0.0"/>
      <field name="LOC" type="int" width="10" default="0"/>
    </card>
  </repeat>
</keyword>
