<keyword name="*DEFINE_ADAPTIVE_SOLID_TO_SPH" support="simulated">
  <doc>Converts solid elements of part or part set IPID into SPH particles (NQ per direction) of part IPSPH with section ISSPH, coupled to the solids (ICPL) from the start (IOPT 0) or on failure (IOPT 1). Simulated: ICPL 1 with IOPT 0, particles bound to their parent hexahedra (docs/coupling.md); other combinations are warned about and leave the solids as they are. The ID option adds the DID/HEADING line (some readers expect that line without the option; not verified).</doc>
  <option name="ID">
    <card name="id">
      <field name="DID" type="int" width="10"/>
      <field name="HEADING" type="string" width="70"/>
    </card>
  </option>
  <card name="1">
    <field name="IPID" type="int" width="10" required="true"/>
    <field name="ITYPE" type="int" width="10" default="0"/>
    <field name="NQ" type="int" width="10" default="1" allowed="0 1 2 3"/>
    <field name="IPSPH" type="int" width="10"/>
    <field name="ISSPH" type="int" width="10"/>
    <field name="ICPL" type="int" width="10" default="0" allowed="0 1 3"/>
    <field name="IOPT" type="int" width="10" default="0" allowed="0 1 2"/>
    <field name="CPCD" type="real" width="10" support="ignored"/>
  </card>
</keyword>
