<keyword name="*SET_SEGMENT" support="simulated" id_pool="set_segment">
  <doc>Segment set: header line, then one segment per line (N1-N4, triangle N4=N3) with attributes A1-A4. Node order gives the normal by the right-hand rule.</doc>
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
    <field name="ITS" type="int" width="10" default="1"/>
  </card>
  <repeat name="segments">
    <card name="segment">
      <field name="N1" type="int" width="10"/>
      <field name="N2" type="int" width="10"/>
      <field name="N3" type="int" width="10"/>
      <field name="N4" type="int" width="10"/>
      <field name="A1" type="real" width="10" default="0.0" doc="segment attributes A1-A4: no simulated keyword reads them"/>
      <field name="A2" type="real" width="10" default="0.0"/>
      <field name="A3" type="real" width="10" default="0.0"/>
      <field name="A4" type="real" width="10" default="0.0"/>
    </card>
  </repeat>
</keyword>
