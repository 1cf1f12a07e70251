<keyword name="*ALE_SMOOTHING" support="parsed">
  <doc>ALE node smoothing along a line between two nodes. Defaults not verified.</doc>
  <card name="1">
    <field name="DNID" type="int" width="10"/>
    <field name="NID1" type="int" width="10"/>
    <field name="NID2" type="int" width="10"/>
    <field name="IPRE" type="int" width="10" default="0"/>
    <field name="XCO" type="real" width="10" default="0.0"/>
    <field name="YCO" type="real" width="10" default="0.0"/>
    <field name="ZCO" type="real" width="10" default="0.0"/>
  </card>
</keyword>
