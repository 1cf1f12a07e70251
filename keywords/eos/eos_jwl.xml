<keyword name="*EOS_JWL" support="parsed" id_pool="eos">
  <doc>Jones-Wilkins-Lee EOS for detonation products.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="EOSID" type="int" width="10" required="true"/>
    <field name="A" type="real" width="10"/>
    <field name="B" type="real" width="10"/>
    <field name="R1" type="real" width="10"/>
    <field name="R2" type="real" width="10"/>
    <field name="OMEG" type="real" width="10"/>
    <field name="E0" type="real" width="10"/>
    <field name="V0" type="real" width="10"/>
  </card>
</keyword>
