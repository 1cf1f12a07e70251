<keyword name="*MAT_SPOTWELD" support="parsed" id_pool="material">
  <doc>Spot-weld beam material with resultant-based failure.</doc>
  <alias name="*MAT_100"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10"/>
    <field name="E" type="real" width="10"/>
    <field name="PR" type="real" width="10"/>
    <field name="SIGY" type="real" width="10"/>
    <field name="EH" type="real" width="10"/>
    <field name="DT" type="real" width="10"/>
    <field name="TFAIL" type="real" width="10"/>
  </card>
  <card name="2" optional="true">
    <field name="EFAIL" type="real" width="10"/>
    <field name="NRR" type="real" width="10"/>
    <field name="NRS" type="real" width="10"/>
    <field name="NRT" type="real" width="10"/>
    <field name="MRR" type="real" width="10"/>
    <field name="MSS" type="real" width="10"/>
    <field name="MTT" type="real" width="10"/>
    <field name="NF" type="real" width="10"/>
  </card>
</keyword>
