<keyword name="*BOUNDARY_TEMPERATURE_SET" support="parsed">
  <doc>Prescribed temperature from curve LCID scaled by CMULT.</doc>
  <repeat name="temperatures">
    <card name="1">
      <field name="NSID" type="int" width="10" required="true"/>
      <field name="LCID" type="int" width="10" default="0"/>
      <field name="CMULT" type="real" width="10" default="1.0"/>
      <field name="LOC" type="int" width="10" default="0"/>
      <field name="TDEATH" type="real" width="10" default="1.0e20"/>
      <field name="TBIRTH" type="real" width="10" default="0.0"/>
    </card>
  </repeat>
</keyword>
