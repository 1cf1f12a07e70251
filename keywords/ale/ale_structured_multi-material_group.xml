<keyword name="*ALE_STRUCTURED_MULTI-MATERIAL_GROUP" support="parsed">
  <doc>Names the multi-material groups of structured ALE (name, material, EOS, reference pressure), one group per line.</doc>
  <repeat name="groups">
    <card name="group">
      <field name="AMMGNM" type="string" width="10"/>
      <field name="MID" type="int" width="10"/>
      <field name="EOSID" type="int" width="10" default="0"/>
      <unused width="40"/>
      <field name="PREF" type="real" width="10" default="0.0"/>
    </card>
  </repeat>
</keyword>
