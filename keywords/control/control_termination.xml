<keyword name="*CONTROL_TERMINATION" support="simulated">
  <doc>End of the run. DTMIN is a factor on the initial time step.</doc>
  <card name="1">
    <field name="ENDTIM" type="real" width="10" default="0.0"/>
    <field name="ENDCYC" type="int" width="10" default="0" doc="0 means no cycle limit"/>
    <field name="DTMIN" type="real" width="10" default="0.0"/>
    <field name="ENDENG" type="real" width="10" default="0.0" support="ignored"/>
    <field name="ENDMAS" type="real" width="10" default="1.0e8" simulated="0" doc="mass-scaling limit: mass scaling is not simulated (0 means the default)"/>
    <field name="NOSOL" type="int" width="10" default="0" allowed="0 1" support="ignored"/>
  </card>
</keyword>
