<keyword name="*MAT_ELASTIC" support="simulated" id_pool="material">
  <doc>Isotropic linear elastic material. DA and DB are beam damping factors. Card 2 exists only when E &lt; 0 (E from a curve). FLUID adds the fluid card (VC, CP).</doc>
  <alias name="*MAT_001"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <option name="FLUID" support="ignored"/>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10" required="true"/>
    <field name="E" type="real" width="10"/>
    <field name="PR" type="real" width="10"/>
    <field name="DA" type="real" width="10" doc="beam damping: no effect on the solids and SPH particles simulated"/>
    <field name="DB" type="real" width="10" doc="beam damping: no effect on the solids and SPH particles simulated"/>
    <field name="K" type="real" width="10" doc="not used (every value gives the same result)"/>
  </card>
  <card name="efunc" when="E &lt; 0">
    <field name="EFUNC" type="string" width="10" default="P"/>
    <field name="CNVT" type="real" width="10" default="0.001"/>
    <field name="ITERLM" type="int" width="10" default="3"/>
  </card>
  <card name="fluid" when="OPTION(FLUID)">
    <field name="VC" type="real" width="10" support="ignored"/>
    <field name="CP" type="real" width="10" default="1.0e20" support="ignored"/>
  </card>
</keyword>
