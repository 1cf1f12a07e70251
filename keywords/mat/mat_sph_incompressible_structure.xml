<keyword name="*MAT_SPH_INCOMPRESSIBLE_STRUCTURE" support="parsed" id_pool="material">
  <doc>Boundary material for incompressible SPH (surface-tension, roughness and adhesion coefficients). Defaults not verified.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10"/>
    <field name="BETA" type="real" width="10"/>
    <field name="ROUGH" type="real" width="10"/>
    <field name="ADH" type="real" width="10"/>
  </card>
</keyword>
