<keyword name="*AIRBAG_SIMPLE_AIRBAG_MODEL" support="parsed">
  <doc>Control-volume airbag with inflator gas (heat capacities CV/CP, temperature T, mass-flow curve LCID) and venting.</doc>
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
    <field name="CV" type="real" width="10"/>
    <field name="CP" type="real" width="10"/>
    <field name="T" type="real" width="10"/>
    <field name="LCID" type="int" width="10"/>
    <field name="MU" type="real" width="10"/>
    <field name="AREA" type="real" width="10"/>
    <field name="PE" type="real" width="10"/>
    <field name="RO" type="real" width="10"/>
  </card>
  <card name="3" optional="true">
    <field name="LOU" type="int" width="10" default="0"/>
    <field name="TEXT" type="real" width="10"/>
    <field name="A" type="real" width="10"/>
    <field name="B" type="real" width="10"/>
    <field name="MW" type="real" width="10"/>
    <field name="GASC" type="real" width="10"/>
  </card>
</keyword>
