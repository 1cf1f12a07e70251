<keyword name="*MAT_NULL" support="simulated" id_pool="material">
  <doc>Material without deviatoric strength, used with an EOS for fluids (solids and SPH). PC is the pressure cutoff (&lt;= 0), MU the dynamic viscosity. YM and PR are used only for null shells and beams in contact.</doc>
  <alias name="*MAT_009"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10" required="true"/>
    <field name="PC" type="real" width="10" default="0.0"/>
    <field name="MU" type="real" width="10" default="0.0"/>
    <field name="TEROD" type="real" width="10" default="0.0"/>
    <field name="CEROD" type="real" width="10" default="0.0"/>
    <field name="YM" type="real" width="10" default="0.0"/>
    <field name="PR" type="real" width="10" default="0.0"/>
  </card>
</keyword>
