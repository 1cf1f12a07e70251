<keyword name="*MESH_SURFACE_NODE" support="parsed">
  <doc>ICFD surface mesh nodes, one per line.</doc>
  <repeat name="nodes">
    <card name="1">
      <field name="NID" type="int" width="8" required="true"/>
      <field name="X" type="real" width="16" default="0.0"/>
      <field name="Y" type="real" width="16" default="0.0"/>
      <field name="Z" type="real" width="16" default="0.0"/>
    </card>
  </repeat>
</keyword>
