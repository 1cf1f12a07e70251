<keyword name="*DEFINE_SPH_MESH_BOX" support="parsed">
  <doc>Generates SPH particles on a regular grid in a box (NX x NY x NZ) for part IPID.</doc>
  <card name="1">
    <field name="XMIN" type="real" width="10"/>
    <field name="YMIN" type="real" width="10"/>
    <field name="ZMIN" type="real" width="10"/>
    <field name="XLEN" type="real" width="10"/>
    <field name="YLEN" type="real" width="10"/>
    <field name="ZLEN" type="real" width="10"/>
  </card>
  <card name="2">
    <field name="IPID" type="int" width="10"/>
    <field name="NX" type="int" width="10"/>
    <field name="NY" type="int" width="10"/>
    <field name="NZ" type="int" width="10"/>
    <unused width="10"/>
    <field name="IDSEG" type="int" width="10" default="0"/>
    <field name="SFSP" type="real" width="10" default="0.0"/>
  </card>
</keyword>
