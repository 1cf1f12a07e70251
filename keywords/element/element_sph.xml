<keyword name="*ELEMENT_SPH" support="simulated" id_pool="element_sph">
  <doc>SPH particles. NID is an existing node; MASS &gt; 0 is the particle mass, MASS &lt; 0 its volume (mass from the part density). NEND &gt; 0 generates particles NID..NEND with the same PID and MASS.</doc>
  <repeat name="particles">
    <card name="particle">
      <field name="NID" type="int" width="8" required="true"/>
      <field name="PID" type="int" width="8" required="true"/>
      <field name="MASS" type="real" width="16" default="0.0"/>
      <field name="NEND" type="int" width="8" default="0"/>
    </card>
  </repeat>
</keyword>
