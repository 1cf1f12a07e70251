<keyword name="*BOUNDARY_PRESCRIBED_MOTION_RIGID" support="simulated">
  <doc>Imposed velocity (VAD 0), acceleration (1) or displacement (2) from curve LCID on rigid parts. DOF 1-3 translations, 4 along vector VID, 5-7 rotations, 8 rotation about VID. DEATH blank or 0 means 1e28. With the ID option every motion starts with its own ID card (LS-DYNA reads one before each entry). The second line exists only for relative-displacement or node-to-node motion.</doc>
  <option name="ID"/>
  <repeat name="motions">
    <card name="id" when="OPTION(ID)">
      <field name="ID" type="int" width="10"/>
      <field name="HEADING" type="string" width="70"/>
    </card>
    <card name="1">
      <field name="PID" type="int" width="10" required="true"/>
      <field name="DOF" type="int" width="10" default="0" simulated="1 2 3 4 5 6 7 8" doc="1-3 translations, 4 along VID, 5-7 rotations, 8 rotation about VID; -4, -8 and 9-12 are not simulated"/>
      <field name="VAD" type="int" width="10" default="0" allowed="0 1 2 3 4" simulated="0 1 2" doc="0 velocity, 1 acceleration, 2 displacement (translations only); 3 and 4 are not simulated"/>
      <field name="LCID" type="int" width="10"/>
      <field name="SF" type="real" width="10" default="1.0"/>
      <field name="VID" type="int" width="10" default="0"/>
      <field name="DEATH" type="real" width="10" default="1.0e28"/>
      <field name="BIRTH" type="real" width="10" default="0.0"/>
    </card>
    <card name="2" when="VAD == 4">
      <field name="OFFSET1" type="real" width="10" default="0.0"/>
      <field name="OFFSET2" type="real" width="10" default="0.0"/>
      <field name="LRB" type="int" width="10" default="0"/>
      <field name="NODE1" type="int" width="10" default="0"/>
      <field name="NODE2" type="int" width="10" default="0"/>
    </card>
  </repeat>
</keyword>
