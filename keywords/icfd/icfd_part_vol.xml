<keyword name="*ICFD_PART_VOL" support="parsed" id_pool="icfd_part">
  <doc>ICFD volume part bounded by the surface parts SPID1-SPID8 (more lines may follow).</doc>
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
  <repeat name="surfaces">
    <card name="surfaces">
      <field name="SPID1" type="int" width="10"/>
      <field name="SPID2" type="int" width="10"/>
      <field name="SPID3" type="int" width="10"/>
      <field name="SPID4" type="int" width="10"/>
      <field name="SPID5" type="int" width="10"/>
      <field name="SPID6" type="int" width="10"/>
      <field name="SPID7" type="int" width="10"/>
      <field name="SPID8" type="int" width="10"/>
    </card>
  </repeat>
</keyword>
