<keyword name="*CONTROL_TIMESTEP" support="simulated">
  <doc>Time-step control. TSSFAC blank or 0 means 0.9. DTINIT 0 means the solver picks the first step.</doc>
  <card name="1">
    <field name="DTINIT" type="real" width="10" default="0.0" doc="0 means solver picks"/>
    <field name="TSSFAC" type="real" width="10" default="0.9" doc="0 or blank means 0.9; negative: curve ID"/>
    <field name="ISDO" type="int" width="10" default="0" support="ignored" doc="shell time-step formula: deformable shells are not simulated"/>
    <field name="TSLIMT" type="real" width="10" default="0.0" support="ignored"/>
    <field name="DT2MS" type="real" width="10" default="0.0" support="ignored" doc="mass scaling is not simulated"/>
    <field name="LCTM" type="int" width="10" default="0"/>
    <field name="ERODE" type="int" width="10" default="0" doc="1: with DTMIN &gt; 0 on *CONTROL_TERMINATION, solids whose step falls below DTMIN x first step are deleted instead of ending the run; shell and beam erosion (10, 11, 100, 101, 111) is not simulated" simulated="0 1"/>
    <field name="MS1ST" type="int" width="10" default="0" support="ignored"/>
  </card>
  <card name="2" optional="true">
    <field name="DT2MSF" type="real" width="10" support="ignored"/>
    <field name="DT2MSLC" type="int" width="10" support="ignored"/>
    <field name="IMSCL" type="int" width="10" support="ignored"/>
    <unused width="20"/>
    <field name="RMSCL" type="real" width="10" default="0.0" support="ignored"/>
    <field name="EMSCL" type="real" width="10" default="0.0" support="ignored"/>
    <field name="IHDO" type="int" width="10" default="0" support="ignored"/>
  </card>
  <card name="3" optional="true">
    <field name="RMAVG" type="real" width="10" support="ignored"/>
    <field name="IGADO" type="int" width="10" default="0" support="ignored"/>
    <field name="DTUSR" type="real" width="10" support="ignored"/>
    <field name="DTDYNV" type="int" width="10" support="ignored"/>
  </card>
</keyword>
