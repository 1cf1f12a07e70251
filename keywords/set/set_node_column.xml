<keyword name="*SET_NODE_COLUMN" support="parsed" id_pool="set_node">
  <doc>Node set with per-node attributes A1-A4, one node per line.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="SID" type="int" width="10" required="true"/>
    <field name="DA1" type="real" width="10" default="0.0"/>
    <field name="DA2" type="real" width="10" default="0.0"/>
    <field name="DA3" type="real" width="10" default="0.0"/>
    <field name="DA4" type="real" width="10" default="0.0"/>
    <field name="SOLVER" type="string" width="10" default="MECH"/>
  </card>
  <repeat name="nodes">
    <card name="node">
      <field name="NID" type="int" width="10"/>
      <field name="A1" type="real" width="10" default="0.0"/>
      <field name="A2" type="real" width="10" default="0.0"/>
      <field name="A3" type="real" width="10" default="0.0"/>
      <field name="A4" type="real" width="10" default="0.0"/>
    </card>
  </repeat>
</keyword>
