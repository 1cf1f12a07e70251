<keyword name="*CONSTRAINED_JOINT_SCREW" support="parsed">
  <doc>Screw joint: node pairs as for a revolute joint plus the screw parameter (PARM), optional curve and type.</doc>
  <option name="ID">
    <card name="id">
      <field name="JID" type="int" width="10"/>
      <field name="HEADING" type="string" width="70"/>
    </card>
  </option>
  <card name="1">
    <field name="N1" type="int" width="10"/>
    <field name="N2" type="int" width="10"/>
    <field name="N3" type="int" width="10"/>
    <field name="N4" type="int" width="10"/>
    <field name="N5" type="int" width="10"/>
    <field name="N6" type="int" width="10"/>
    <field name="RPS" type="real" width="10" default="1.0"/>
    <field name="DAMP" type="real" width="10" default="1.0"/>
  </card>
  <card name="2" optional="true">
    <field name="PARM" type="real" width="10"/>
    <field name="LCID" type="int" width="10" default="0"/>
    <field name="TYPE" type="int" width="10" default="0"/>
    <field name="R1" type="real" width="10" default="0.0"/>
  </card>
</keyword>
