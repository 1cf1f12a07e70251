<keyword name="*LOAD_RIGID_BODY" support="parsed">
  <doc>Force or moment on a rigid body from curve LCID (DOF 1-3 forces, 4-6 moments).</doc>
  <repeat name="loads">
    <card name="1">
      <field name="PID" type="int" width="10" required="true"/>
      <field name="DOF" type="int" width="10"/>
      <field name="LCID" type="int" width="10"/>
      <field name="SF" type="real" width="10" default="1.0"/>
      <field name="CID" type="int" width="10" default="0"/>
      <field name="M1" type="int" width="10" default="0"/>
      <field name="M2" type="int" width="10" default="0"/>
      <field name="M3" type="int" width="10" default="0"/>
    </card>
  </repeat>
</keyword>
