<keyword name="*MAT_MOONEY-RIVLIN_RUBBER" support="parsed" id_pool="material">
  <doc>Mooney-Rivlin rubber; card 2 fits A and B from test data when given.</doc>
  <alias name="*MAT_027"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10"/>
    <field name="PR" type="real" width="10"/>
    <field name="A" type="real" width="10"/>
    <field name="B" type="real" width="10"/>
    <field name="REF" type="real" width="10" default="0.0"/>
  </card>
  <card name="2" optional="true">
    <field name="SGL" type="real" width="10"/>
    <field name="SW" type="real" width="10"/>
    <field name="ST" type="real" width="10"/>
    <field name="LCID" type="int" width="10"/>
  </card>
</keyword>
