<keyword name="*CONSTRAINED_EXTRA_NODES_SET" support="simulated">
  <doc>Adds the nodes of set NSID to rigid part PID. IFLAG=1 updates the rigid body's mass properties with the nodal masses.</doc>
  <repeat name="sets">
    <card name="1">
      <field name="PID" type="int" width="10" required="true"/>
      <field name="NSID" type="int" width="10" required="true"/>
      <field name="IFLAG" type="int" width="10" default="0" allowed="0 1" doc="the masses of the extra nodes (from their elements) always update the rigid body's mass properties, as IFLAG 1 does"/>
    </card>
  </repeat>
</keyword>
