<keyword name="*SECTION_SEATBELT" support="parsed" id_pool="section">
  <doc>Seatbelt element section: cross-section area and thickness.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="SECID" type="int" width="10" required="true"/>
    <field name="AREA" type="real" width="10" default="0.0"/>
    <field name="THICK" type="real" width="10" default="0.0"/>
  </card>
</keyword>
