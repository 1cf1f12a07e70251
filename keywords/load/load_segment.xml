<keyword name="*LOAD_SEGMENT" support="parsed">
  <doc>Pressure on a segment (N1-N4) from curve LCID scaled by SF, starting at time AT.</doc>
  <option name="ID">
    <card name="id">
      <field name="ID" type="int" width="10"/>
      <field name="HEADING" type="string" width="70"/>
    </card>
  </option>
  <repeat name="segments">
    <card name="1">
      <field name="LCID" type="int" width="10"/>
      <field name="SF" type="real" width="10" default="1.0"/>
      <field name="AT" type="real" width="10" default="0.0"/>
      <field name="N1" type="int" width="10"/>
      <field name="N2" type="int" width="10"/>
      <field name="N3" type="int" width="10"/>
      <field name="N4" type="int" width="10"/>
      <field name="N5" type="int" width="10"/>
    </card>
  </repeat>
</keyword>
