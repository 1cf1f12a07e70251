<keyword name="*INITIAL_VELOCITY_GENERATION" support="simulated">
  <doc>Initial rigid-body-like velocity field (translation plus rotation OMEGA about an axis through XC,YC,ZC with direction NX,NY,NZ) for a part set (STYP 1), part (2) or node set (3). Pairs of lines repeat.</doc>
  <option name="START_TIME"/>
  <repeat name="generations">
    <card name="1">
      <field name="ID" type="int" width="10" default="0"/>
      <field name="STYP" type="int" width="10" default="1" allowed="0 1 2 3" doc="1 part set, 2 part, 3 node set"/>
      <field name="OMEGA" type="real" width="10" default="0.0"/>
      <field name="VX" type="real" width="10" default="0.0"/>
      <field name="VY" type="real" width="10" default="0.0"/>
      <field name="VZ" type="real" width="10" default="0.0"/>
      <field name="IVATN" type="int" width="10" default="0" simulated="0" doc="1 (velocities for the slave and extra nodes of rigid bodies) is not simulated"/>
      <field name="ICID" type="int" width="10" default="0"/>
    </card>
    <card name="2">
      <field name="XC" type="real" width="10" default="0.0"/>
      <field name="YC" type="real" width="10" default="0.0"/>
      <field name="ZC" type="real" width="10" default="0.0"/>
      <field name="NX" type="real" width="10" default="0.0"/>
      <field name="NY" type="real" width="10" default="0.0"/>
      <field name="NZ" type="real" width="10" default="0.0"/>
      <field name="PHASE" type="int" width="10" default="0" doc="1 applies the velocities after dynamic relaxation; without dynamic relaxation both values give the same result"/>
      <field name="IRIGID" type="int" width="10" default="0" doc="which *PART_INERTIA velocities to overwrite: no effect, every rigid body takes its velocity from its nodes"/>
    </card>
  </repeat>
</keyword>
