<keyword name="*SET_SOLID" support="simulated" id_pool="set_solid">
  <doc>Solid element set: SID and SOLVER, then element IDs eight per line.</doc>
  <alias name="*SET_SOLID_LIST"/>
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
  <repeat name="elements">
    <card name="elements">
      <field name="K1" type="int" width="10"/>
      <field name="K2" type="int" width="10"/>
      <field name="K3" type="int" width="10"/>
      <field name="K4" type="int" width="10"/>
      <field name="K5" type="int" width="10"/>
      <field name="K6" type="int" width="10"/>
      <field name="K7" type="int" width="10"/>
      <field name="K8" type="int" width="10"/>
    </card>
  </repeat>
</keyword>
