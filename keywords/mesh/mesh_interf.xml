<keyword name="*MESH_INTERF" support="parsed">
  <doc>Surface parts of an ICFD volume treated as internal interfaces, eight per line.</doc>
  <card name="1">
    <field name="VOLID" type="int" width="10" required="true"/>
  </card>
  <repeat name="parts">
    <card name="parts">
      <field name="PID1" type="int" width="10"/>
      <field name="PID2" type="int" width="10"/>
      <field name="PID3" type="int" width="10"/>
      <field name="PID4" type="int" width="10"/>
      <field name="PID5" type="int" width="10"/>
      <field name="PID6" type="int" width="10"/>
      <field name="PID7" type="int" width="10"/>
      <field name="PID8" type="int" width="10"/>
    </card>
  </repeat>
</keyword>
