<keyword name="*DATABASE_SALE" support="parsed">
  <doc>Switches structured-ALE output on (1) or off (0).</doc>
  <card name="1">
    <field name="ON/OFF" type="int" width="10" default="0" allowed="0 1"/>
  </card>
</keyword>
