<keyword name="*SET_NODE_LIST" support="simulated" id_pool="set_node">
  <doc>Node set: header line, then node IDs eight per line. SMOOTH and COLLECT are accepted options with the same layout (COLLECT merges sets of the same SID).</doc>
  <alias name="*SET_NODE"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <option name="SMOOTH"/>
  <option name="COLLECT"/>
  <card name="1">
    <field name="SID" type="int" width="10" required="true"/>
    <field name="DA1" type="real" width="10" default="0.0" doc="attributes DA1-DA4: no simulated keyword reads them, so every value gives the same result"/>
    <field name="DA2" type="real" width="10" default="0.0"/>
    <field name="DA3" type="real" width="10" default="0.0"/>
    <field name="DA4" type="real" width="10" default="0.0"/>
    <field name="SOLVER" type="string" width="10" default="MECH"/>
    <field name="ITS" type="int" width="10" default="1"/>
  </card>
  <repeat name="nodes">
    <card name="nodes">
      <field name="NID1" type="int" width="10"/>
      <field name="NID2" type="int" width="10"/>
      <field name="NID3" type="int" width="10"/>
      <field name="NID4" type="int" width="10"/>
      <field name="NID5" type="int" width="10"/>
      <field name="NID6" type="int" width="10"/>
      <field name="NID7" type="int" width="10"/>
      <field name="NID8" type="int" width="10"/>
    </card>
  </repeat>
</keyword>
