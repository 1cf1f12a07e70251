<keyword name="*ELEMENT_DISCRETE" support="parsed" id_pool="element_discrete">
  <doc>Springs and dampers between two nodes: orientation VID, scale S, print flag PF, initial offset.</doc>
  <repeat name="elements">
    <card name="element">
      <field name="EID" type="int" width="8" required="true"/>
      <field name="PID" type="int" width="8" required="true"/>
      <field name="N1" type="int" width="8"/>
      <field name="N2" type="int" width="8"/>
      <field name="VID" type="int" width="8" default="0"/>
      <field name="S" type="real" width="16" default="1.0"/>
      <field name="PF" type="int" width="8" default="0"/>
      <field name="OFFSET" type="real" width="16" default="0.0"/>
    </card>
  </repeat>
</keyword>
