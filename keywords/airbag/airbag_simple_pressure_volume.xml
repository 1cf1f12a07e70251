<keyword name="*AIRBAG_SIMPLE_PRESSURE_VOLUME" support="parsed">
  <doc>Control volume whose pressure follows CN/V scaled by curve LCID. Layout not verified.</doc>
  <option name="ID">
    <card name="id">
      <field name="ID" type="int" width="10"/>
      <field name="HEADING" type="string" width="70"/>
    </card>
  </option>
  <card name="1">
    <field name="SID" type="int" width="10" required="true"/>
    <field name="SIDTYP" type="int" width="10" default="0"/>
    <field name="RBID" type="int" width="10" default="0"/>
    <field name="VSCA" type="real" width="10" default="1.0"/>
    <field name="PSCA" type="real" width="10" default="1.0"/>
    <field name="VINI" type="real" width="10" default="0.0"/>
    <field name="MWD" type="real" width="10" default="0.0"/>
    <field name="SPSF" type="real" width="10" default="0.0"/>
  </card>
  <card name="2">
    <field name="CN" type="real" width="10"/>
    <field name="BETA" type="real" width="10" default="1.0"/>
    <field name="LCID" type="int" width="10"/>
    <field name="LCIDDR" type="int" width="10"/>
  </card>
</keyword>
