<keyword name="*DEFINE_SPH_MESH_SURFACE" support="parsed">
  <doc>Generates SPH particles inside or on a closed surface, one definition per line.</doc>
  <repeat name="surfaces">
    <card name="1">
      <field name="SID" type="int" width="10"/>
      <field name="TYPE" type="int" width="10"/>
      <field name="SPHPID" type="int" width="10"/>
      <field name="SPHXID" type="int" width="10" default="0"/>
      <field name="NSID" type="int" width="10" default="0"/>
      <field name="SPACE" type="real" width="10"/>
      <field name="IOUT" type="int" width="10" default="0"/>
    </card>
  </repeat>
</keyword>
