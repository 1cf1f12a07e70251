<keyword name="*MAT_SPH_INCOMPRESSIBLE_FLUID" support="parsed" id_pool="material">
  <doc>Fluid for incompressible SPH: density, dynamic viscosity and surface-tension coefficients. Defaults not verified.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10"/>
    <field name="MU" type="real" width="10"/>
    <field name="GAMMA1" type="real" width="10"/>
    <field name="GAMMA2" type="real" width="10"/>
    <field name="STENS" type="real" width="10"/>
  </card>
</keyword>
