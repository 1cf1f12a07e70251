<keyword name="*SET_SHELL_GENERAL" support="parsed" id_pool="set_shell">
  <doc>Shell set from rules (ALL, ELEM, PART, BOX, DBOX, SET, ...).</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <option name="COLLECT"/>
  <card name="1">
    <field name="SID" type="int" width="10" required="true"/>
    <field name="DA1" type="real" width="10" default="0.0"/>
    <field name="DA2" type="real" width="10" default="0.0"/>
    <field name="DA3" type="real" width="10" default="0.0"/>
    <field name="DA4" type="real" width="10" default="0.0"/>
  </card>
  <repeat name="rules">
    <card name="rule">
      <field name="OPTION" type="string" width="10"/>
      <field name="E1" type="int" width="10"/>
      <field name="E2" type="int" width="10"/>
      <field name="E3" type="int" width="10"/>
      <field name="E4" type="int" width="10"/>
      <field name="E5" type="int" width="10"/>
      <field name="E6" type="int" width="10"/>
      <field name="E7" type="int" width="10"/>
    </card>
  </repeat>
</keyword>
