<keyword name="*BOUNDARY_ACOUSTIC_COUPLING" support="parsed">
  <doc>Couples acoustic volume elements to the structure over segment set SSID.</doc>
  <card name="1">
    <field name="SSID" type="int" width="10"/>
  </card>
</keyword>
