<keyword name="*ICFD_SECTION" support="parsed" id_pool="icfd_section">
  <doc>ICFD section.</doc>
  <card name="1">
    <field name="SID" type="int" width="10" required="true"/>
  </card>
</keyword>
