<keyword name="*ELEMENT_TSHELL" support="parsed" id_pool="element_tshell">
  <doc>Thick shell elements with 8 nodes.</doc>
  <repeat name="elements">
    <card name="element">
      <field name="EID" type="int" width="8" required="true"/>
      <field name="PID" type="int" width="8" required="true"/>
      <field name="N1" type="int" width="8"/>
      <field name="N2" type="int" width="8"/>
      <field name="N3" type="int" width="8"/>
      <field name="N4" type="int" width="8"/>
      <field name="N5" type="int" width="8"/>
      <field name="N6" type="int" width="8"/>
      <field name="N7" type="int" width="8"/>
      <field name="N8" type="int" width="8"/>
    </card>
  </repeat>
</keyword>
