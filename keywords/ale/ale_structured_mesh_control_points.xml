<keyword name="*ALE_STRUCTURED_MESH_CONTROL_POINTS" support="parsed">
  <doc>Control points (node index N, coordinate X, spacing ratio) along one axis of a structured ALE mesh, one point per line.</doc>
  <card name="1">
    <field name="CPID" type="int" width="10" required="true"/>
    <unused width="10"/>
    <field name="ICASE" type="int" width="10" default="0"/>
    <field name="SFO" type="real" width="10" default="1.0"/>
    <unused width="10"/>
    <field name="OFFO" type="real" width="10" default="0.0"/>
  </card>
  <repeat name="points">
    <card name="point">
      <field name="N" type="int" width="20" default="0"/>
      <field name="X" type="real" width="20"/>
      <field name="RATIO" type="real" width="20" default="0.0"/>
    </card>
  </repeat>
</keyword>
