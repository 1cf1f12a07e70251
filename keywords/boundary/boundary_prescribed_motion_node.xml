<keyword name="*BOUNDARY_PRESCRIBED_MOTION_NODE" support="simulated">
  <doc>Imposed velocity (VAD 0), acceleration (1) or displacement (2) from curve LCID on nodes. DOF 1-3 translations, 4 along vector VID (-4: and no motion normal to it), 5-7 rotations, 8 rotation about VID. Simulated for nodes: DOF 1-3 and +-4 with VAD 0-2; DOF 5-8 (nodes carry translations only), 9-11, 12 and VAD 3/4 (rigid bodies only) are errors. DEATH blank or 0 means 1e28. With the ID option every motion starts with its own ID card (LS-DYNA reads one before each entry). The second line exists only for relative-displacement or node-to-node motion. *BOUNDARY_PRESCRIBED_MOTION is the older name; _NODES is a spelling found in decks.</doc>
  <alias name="*BOUNDARY_PRESCRIBED_MOTION"/>
  <alias name="*BOUNDARY_PRESCRIBED_MOTION_NODES"/>
  <option name="ID"/>
  <repeat name="motions">
    <card name="id" when="OPTION(ID)">
      <field name="ID" type="int" width="10"/>
      <field name="HEADING" type="string" width="70"/>
    </card>
    <card name="1">
      <field name="NID" type="int" width="10" required="true"/>
      <field name="DOF" type="int" width="10" default="0"/>
      <field name="VAD" type="int" width="10" default="0" allowed="0 1 2 3 4"/>
      <field name="LCID" type="int" width="10"/>
      <field name="SF" type="real" width="10" default="1.0"/>
      <field name="VID" type="int" width="10" default="0"/>
      <field name="DEATH" type="real" width="10" default="1.0e28"/>
      <field name="BIRTH" type="real" width="10" default="0.0"/>
    </card>
    <card name="2" when="abs(DOF) in (9, 10, 11) or VAD == 4">
      <field name="OFFSET1" type="real" width="10" default="0.0"/>
      <field name="OFFSET2" type="real" width="10" default="0.0"/>
      <field name="LRB" type="int" width="10" default="0"/>
      <field name="NODE1" type="int" width="10" default="0"/>
      <field name="NODE2" type="int" width="10" default="0"/>
    </card>
  </repeat>
</keyword>
