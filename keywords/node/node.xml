<keyword name="*NODE" support="simulated" id_pool="node">
  <doc>Nodal coordinates, one node per line. TC and RC are constraint codes 0-7 (0 free, 1 x, 2 y, 3 z, 4 x+y, 5 y+z, 6 z+x, 7 all).</doc>
  <repeat name="nodes">
    <card name="node">
      <field name="NID" type="int" width="8" required="true"/>
      <field name="X" type="real" width="16" default="0.0"/>
      <field name="Y" type="real" width="16" default="0.0"/>
      <field name="Z" type="real" width="16" default="0.0"/>
      <field name="TC" type="int" width="8" default="0" allowed="0 1 2 3 4 5 6 7"/>
      <field name="RC" type="int" width="8" default="0" allowed="0 1 2 3 4 5 6 7" doc="rotational constraints: the simulated nodes carry translations only, so every value gives the same result"/>
    </card>
  </repeat>
</keyword>
