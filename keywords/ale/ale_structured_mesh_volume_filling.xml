<keyword name="*ALE_STRUCTURED_MESH_VOLUME_FILLING" support="parsed">
  <doc>Fills a geometric region of a structured ALE mesh with multi-material group AMMGTO.</doc>
  <card name="1">
    <field name="MSHID" type="int" width="10" default="0"/>
    <unused width="10"/>
    <field name="AMMGTO" type="string" width="10" default="0"/>
    <unused width="10"/>
    <field name="NSAMPLE" type="int" width="10" default="3"/>
    <unused width="20"/>
    <field name="VID" type="int" width="10" default="0"/>
  </card>
  <card name="2">
    <field name="GEOM" type="string" width="10" default="ALL"/>
    <field name="IN/OUT" type="int" width="10" default="0"/>
    <field name="E1" type="real" width="10"/>
    <field name="E2" type="real" width="10"/>
    <field name="E3" type="real" width="10"/>
    <field name="E4" type="real" width="10"/>
    <field name="E5" type="real" width="10"/>
  </card>
</keyword>
