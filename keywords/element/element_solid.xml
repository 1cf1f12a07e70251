<keyword name="*ELEMENT_SOLID" support="simulated" id_pool="element_solid">
  <doc>Solid elements, one line per element with EID, PID and 8 nodes (tetrahedron: N4=N5=N6=N7=N8; wedge: N5=N6, N7=N8). The two-line 10-node form (EID PID on one line, N1-N10 on the next) cannot be told apart by this layout and is left to the reader. ORTHO adds two lines with vectors A and D.</doc>
  <option name="ORTHO"/>
  <repeat name="elements">
    <card name="element">
      <field name="EID" type="int" width="8" required="true"/>
      <field name="PID" type="int" width="8" required="true"/>
      <field name="N1" type="int" width="8"/>
      <field name="N2" type="int" width="8"/>
      <field name="N3" type="int" width="8"/>
      <field name="N4" type="int" width="8"/>
      <field name="N5" type="int" width="8"/>
      <field name="N6" type="int" width="8"/>
      <field name="N7" type="int" width="8"/>
      <field name="N8" type="int" width="8"/>
    </card>
    <card name="ortho_a" when="OPTION(ORTHO)">
      <field name="A1" type="real" width="16" doc="material directions: no effect on the isotropic solid materials simulated"/>
      <field name="A2" type="real" width="16"/>
      <field name="A3" type="real" width="16"/>
    </card>
    <card name="ortho_d" when="OPTION(ORTHO)">
      <field name="D1" type="real" width="16"/>
      <field name="D2" type="real" width="16"/>
      <field name="D3" type="real" width="16"/>
    </card>
  </repeat>
</keyword>
