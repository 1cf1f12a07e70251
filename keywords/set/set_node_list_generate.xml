<keyword name="*SET_NODE_LIST_GENERATE" support="simulated" id_pool="set_node">
  <doc>Node set from up to four ID ranges per line (B1BEG-B1END, ...).</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <option name="COLLECT"/>
  <card name="1">
    <field name="SID" type="int" width="10" required="true"/>
    <field name="DA1" type="real" width="10" default="0.0" doc="attributes DA1-DA4: no simulated keyword reads them, so every value gives the same result"/>
    <field name="DA2" type="real" width="10" default="0.0"/>
    <field name="DA3" type="real" width="10" default="0.0"/>
    <field name="DA4" type="real" width="10" default="0.0"/>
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
