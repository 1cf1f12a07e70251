<keyword name="*SET_PART_LIST" support="simulated" id_pool="set_part">
  <doc>Part set: header line, then part IDs eight per line.</doc>
  <alias name="*SET_PART"/>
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
  <repeat name="parts">
    <card name="parts">
      <field name="PID1" type="int" width="10"/>
      <field name="PID2" type="int" width="10"/>
      <field name="PID3" type="int" width="10"/>
      <field name="PID4" type="int" width="10"/>
      <field name="PID5" type="int" width="10"/>
      <field name="PID6" type="int" width="10"/>
      <field name="PID7" type="int" width="10"/>
      <field name="PID8" type="int" width="10"/>
    </card>
  </repeat>
</keyword>
