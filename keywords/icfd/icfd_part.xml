<keyword name="*ICFD_PART" support="parsed" id_pool="icfd_part">
  <doc>ICFD surface part with section and material.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="PID" type="int" width="10" required="true"/>
    <field name="SECID" type="int" width="10"/>
    <field name="MID" type="int" width="10"/>
  </card>
</keyword>
