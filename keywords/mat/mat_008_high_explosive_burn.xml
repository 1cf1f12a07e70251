<keyword name="*MAT_HIGH_EXPLOSIVE_BURN" support="parsed" id_pool="material">
  <doc>Detonation (burn fraction) model for high explosives; used with an EOS such as *EOS_JWL.</doc>
  <alias name="*MAT_008"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10"/>
    <field name="D" type="real" width="10"/>
    <field name="PCJ" type="real" width="10"/>
    <field name="BETA" type="real" width="10" default="0.0"/>
    <field name="K" type="real" width="10"/>
    <field name="G" type="real" width="10"/>
    <field name="SIGY" type="real" width="10"/>
  </card>
</keyword>
