<keyword name="*CONSTRAINED_EXTRA_NODES_NODE" support="simulated">
  <doc>Adds single nodes to rigid part PID. IFLAG=1 updates the rigid body's mass properties with the nodal masses.</doc>
  <repeat name="nodes">
    <card name="1">
      <field name="PID" type="int" width="10" required="true"/>
      <field name="NID" type="int" width="10" required="true"/>
      <field name="IFLAG" type="int" width="10" default="0" allowed="0 1" doc="the masses of the extra nodes (from their elements) always update the rigid body's mass properties, as IFLAG 1 does"/>
    </card>
  </repeat>
</keyword>
