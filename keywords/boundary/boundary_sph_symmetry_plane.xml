<keyword name="*BOUNDARY_SPH_SYMMETRY_PLANE" support="simulated">
  <doc>SPH symmetry plane through the tail point with normal from tail to head, pointing into the particle side; ghost particles mirror the particles.</doc>
  <repeat name="planes">
    <card name="plane">
      <field name="VTX" type="real" width="10" default="0.0"/>
      <field name="VTY" type="real" width="10" default="0.0"/>
      <field name="VTZ" type="real" width="10" default="0.0"/>
      <field name="VHX" type="real" width="10" default="0.0"/>
      <field name="VHY" type="real" width="10" default="0.0"/>
      <field name="VHZ" type="real" width="10" default="0.0"/>
    </card>
  </repeat>
</keyword>
