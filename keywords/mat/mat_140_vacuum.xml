<keyword name="*MAT_VACUUM" support="parsed" id_pool="material">
  <doc>Void material for multi-material ALE.</doc>
  <alias name="*MAT_140"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RHO" type="real" width="10"/>
  </card>
</keyword>
