<keyword name="*SET_SOLID_GENERATE" support="parsed" id_pool="set_solid">
  <doc>Solid set from up to four element ID ranges per line.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <option name="COLLECT"/>
  <card name="1">
    <field name="SID" type="int" width="10" required="true"/>
    <field name="SOLVER" type="string" width="10" default="MECH"/>
  </card>
  <repeat name="ranges">
    <card name="ranges">
      <field name="B1BEG" type="int" width="10"/>
      <field name="B1END" type="int" width="10"/>
      <field name="B2BEG" type="int" width="10"/>
      <field name="B2END" type="int" width="10"/>
      <field name="B3BEG" type="int" width="10"/>
      <field name="B3END" type="int" width="10"/>
      <field name="B4BEG" type="int" width="10"/>
      <field name="B4END" type="int" width="10"/>
    </card>
  </repeat>
</keyword>
