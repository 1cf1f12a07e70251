<keyword name="*ALE_STRUCTURED_MESH_REFINE" support="parsed">
  <doc>Refines a structured ALE mesh by factors IFX, IFY, IFZ. Defaults not verified.</doc>
  <card name="1">
    <field name="MSHID" type="int" width="10" required="true"/>
    <field name="IFX" type="int" width="10" default="1"/>
    <field name="IFY" type="int" width="10" default="1"/>
    <field name="IFZ" type="int" width="10" default="1"/>
  </card>
</keyword>
