<keyword name="*BOUNDARY_SPC_SET" support="simulated">
  <doc>Single-point constraints on node sets: 1 fixes the DOF in system CID. BIRTH_DEATH adds an activity window line.</doc>
  <option name="ID">
    <card name="id">
      <field name="ID" type="int" width="10"/>
      <field name="HEADING" type="string" width="70"/>
    </card>
  </option>
  <option name="BIRTH_DEATH"/>
  <repeat name="constraints">
    <card name="1">
      <field name="NSID" type="int" width="10" required="true"/>
      <field name="CID" type="int" width="10" default="0"/>
      <field name="DOFX" type="int" width="10" default="0" allowed="0 1"/>
      <field name="DOFY" type="int" width="10" default="0" allowed="0 1"/>
      <field name="DOFZ" type="int" width="10" default="0" allowed="0 1"/>
      <field name="DOFRX" type="int" width="10" default="0" allowed="0 1" doc="the simulated nodes carry translations only: no effect"/>
      <field name="DOFRY" type="int" width="10" default="0" allowed="0 1" doc="no effect (translations only)"/>
      <field name="DOFRZ" type="int" width="10" default="0" allowed="0 1" doc="no effect (translations only)"/>
    </card>
    <card name="birth_death" when="OPTION(BIRTH_DEATH)">
      <field name="BIRTH" type="real" width="10" default="0.0"/>
      <field name="DEATH" type="real" width="10" default="1.0e20"/>
    </card>
  </repeat>
</keyword>
