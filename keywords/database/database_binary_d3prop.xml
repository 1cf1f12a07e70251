<keyword name="*DATABASE_BINARY_D3PROP" support="parsed">
  <doc>Writes material, section and wall properties to d3prop (IFILE 1) or d3plot (2).</doc>
  <card name="1">
    <field name="IFILE" type="int" width="10" default="1" allowed="0 1 2"/>
    <field name="IMATL" type="int" width="10" default="0" allowed="0 1"/>
    <field name="IWALL" type="int" width="10" default="0" allowed="0 1"/>
  </card>
</keyword>
