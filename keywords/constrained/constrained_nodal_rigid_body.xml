<keyword name="*CONSTRAINED_NODAL_RIGID_BODY" support="simulated" id_pool="part">
  <doc>Rigid body formed by the nodes of set NSID; PID is its ID in the part ID space. SPC adds centre-of-mass constraint codes, INERTIA mass/inertia/initial velocity lines.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <option name="SPC" support="ignored"/>
  <option name="INERTIA" support="ignored"/>
  <repeat name="bodies">
    <card name="1">
      <field name="PID" type="int" width="10" required="true"/>
      <field name="CID" type="int" width="10" default="0" support="ignored" doc="local output system: rbdout is written in global axes"/>
      <field name="NSID" type="int" width="10" required="true"/>
      <field name="PNODE" type="int" width="10" default="0" support="ignored"/>
      <field name="IPRT" type="int" width="10" default="0" simulated="0 1" doc="rbdout is written for every rigid body; 2 (not written) is not simulated"/>
      <field name="DRFLAG" type="int" width="10" default="0"/>
      <field name="RRFLAG" type="int" width="10" default="0"/>
    </card>
    <card name="spc" when="OPTION(SPC)">
      <field name="CMO" type="real" width="10" default="0.0"/>
      <field name="CON1" type="real" width="10" default="0.0"/>
      <field name="CON2" type="real" width="10" default="0.0"/>
    </card>
    <card name="inertia1" when="OPTION(INERTIA)">
      <field name="XC" type="real" width="10"/>
      <field name="YC" type="real" width="10"/>
      <field name="ZC" type="real" width="10"/>
      <field name="TM" type="real" width="10"/>
      <field name="NODEID" type="int" width="10"/>
    </card>
    <card name="inertia2" when="OPTION(INERTIA)">
      <field name="IXX" type="real" width="10"/>
      <field name="IXY" type="real" width="10"/>
      <field name="IXZ" type="real" width="10"/>
      <field name="IYY" type="real" width="10"/>
      <field name="IYZ" type="real" width="10"/>
      <field name="IZZ" type="real" width="10"/>
    </card>
    <card name="inertia3" when="OPTION(INERTIA)">
      <field name="VTX" type="real" width="10"/>
      <field name="VTY" type="real" width="10"/>
      <field name="VTZ" type="real" width="10"/>
      <field name="VRX" type="real" width="10"/>
      <field name="VRY" type="real" width="10"/>
      <field name="VRZ" type="real" width="10"/>
    </card>
  </repeat>
</keyword>
