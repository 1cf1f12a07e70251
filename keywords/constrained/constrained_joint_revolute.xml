<keyword name="*CONSTRAINED_JOINT_REVOLUTE" support="parsed">
  <doc>Revolute joint by two coincident node pairs (N1/N2, N3/N4) along the axis. Options (ID, LOCAL, FAILURE) beyond ID are not modelled.</doc>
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
</keyword>
