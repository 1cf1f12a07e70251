<keyword name="*DEFINE_COORDINATE_SYSTEM" support="parsed" id_pool="coordinate">
  <doc>Local system from origin (XO,YO,ZO), a point on the local x axis (XL,YL,ZL) and a point in the local x-y plane (XP,YP,ZP).</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="CID" type="int" width="10" required="true"/>
    <field name="XO" type="real" width="10" default="0.0"/>
    <field name="YO" type="real" width="10" default="0.0"/>
    <field name="ZO" type="real" width="10" default="0.0"/>
    <field name="XL" type="real" width="10" default="0.0"/>
    <field name="YL" type="real" width="10" default="0.0"/>
    <field name="ZL" type="real" width="10" default="0.0"/>
    <field name="CIDL" type="int" width="10" default="0"/>
  </card>
  <card name="2">
    <field name="XP" type="real" width="10" default="0.0"/>
    <field name="YP" type="real" width="10" default="0.0"/>
    <field name="ZP" type="real" width="10" default="0.0"/>
  </card>
</keyword>
