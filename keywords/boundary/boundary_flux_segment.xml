<keyword name="*BOUNDARY_FLUX_SEGMENT" support="parsed">
  <doc>Heat flux on segments: a segment line (N1-N4) followed by the flux curve and nodal multipliers, repeated.</doc>
  <repeat name="segments">
    <card name="segment">
      <field name="N1" type="int" width="10"/>
      <field name="N2" type="int" width="10"/>
      <field name="N3" type="int" width="10"/>
      <field name="N4" type="int" width="10"/>
    </card>
    <card name="flux">
      <field name="LCID" type="int" width="10" default="0"/>
      <field name="MLC1" type="real" width="10" default="0.0"/>
      <field name="MLC2" type="real" width="10" default="0.0"/>
      <field name="MLC3" type="real" width="10" default="0.0"/>
      <field name="MLC4" type="real" width="10" default="0.0"/>
      <field name="LOC" type="int" width="10" default="0"/>
      <field name="NHISV" type="int" width="10" default="0"/>
    </card>
  </repeat>
</keyword>
