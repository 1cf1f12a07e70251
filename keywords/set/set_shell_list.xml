<keyword name="*SET_SHELL_LIST" support="simulated" id_pool="set_shell">
  <doc>Shell element set: header line, then element IDs eight per line.</doc>
  <alias name="*SET_SHELL"/>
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
  </card>
  <repeat name="elements">
    <card name="elements">
      <field name="EID1" type="int" width="10"/>
      <field name="EID2" type="int" width="10"/>
      <field name="EID3" type="int" width="10"/>
      <field name="EID4" type="int" width="10"/>
      <field name="EID5" type="int" width="10"/>
      <field name="EID6" type="int" width="10"/>
      <field name="EID7" type="int" width="10"/>
      <field name="EID8" type="int" width="10"/>
    </card>
  </repeat>
</keyword>
