<keyword name="*SET_SHELL_LIST_GENERATE_INCREMENT" support="parsed" id_pool="set_shell">
  <doc>Shell set from ranges with an increment, one range per line (same layout as the node-set form).</doc>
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
  </card>
  <repeat name="ranges">
    <card name="range">
      <field name="BBEG" type="int" width="10"/>
      <field name="BEND" type="int" width="10"/>
      <field name="INCR" type="int" width="10" default="1"/>
    </card>
  </repeat>
</keyword>
