<keyword name="*INITIAL_VELOCITY_NODE" support="simulated">
  <doc>Initial velocity per node.</doc>
  <repeat name="nodes">
    <card name="node">
      <field name="NID" type="int" width="10" required="true"/>
      <field name="VX" type="real" width="10" default="0.0"/>
      <field name="VY" type="real" width="10" default="0.0"/>
      <field name="VZ" type="real" width="10" default="0.0"/>
      <field name="VXR" type="real" width="10" default="0.0"/>
      <field name="VYR" type="real" width="10" default="0.0"/>
      <field name="VZR" type="real" width="10" default="0.0"/>
      <field name="ICID" type="int" width="10" default="0"/>
    </card>
  </repeat>
</keyword>
