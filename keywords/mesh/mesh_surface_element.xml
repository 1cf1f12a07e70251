<keyword name="*MESH_SURFACE_ELEMENT" support="parsed">
  <doc>ICFD surface mesh elements, one per line.</doc>
  <repeat name="elements">
    <card name="1">
      <field name="EID" type="int" width="8" required="true"/>
      <field name="PID" type="int" width="8"/>
      <field name="N1" type="int" width="8"/>
      <field name="N2" type="int" width="8"/>
      <field name="N3" type="int" width="8"/>
      <field name="N4" type="int" width="8"/>
    </card>
  </repeat>
</keyword>
