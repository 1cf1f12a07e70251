<keyword name="*SET_NODE_LIST_GENERATE_INCREMENT" support="parsed" id_pool="set_node">
  <doc>Node set from ranges with an increment (BBEG, BBEG+INCR, ... up to BEND), one range per line.</doc>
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
    <field name="ITS" type="int" width="10" default="1"/>
  </card>
  <repeat name="ranges">
    <card name="range">
      <field name="BBEG" type="int" width="10"/>
      <field name="BEND" type="int" width="10"/>
      <field name="INCR" type="int" width="10"/>
    </card>
  </repeat>
</keyword>
