<keyword name="*LOAD_BODY_Z" support="simulated">
  <doc>Base acceleration in global Z from curve LCID scaled by SF, applied to all nodes (the body force acts opposite to the given acceleration). LCIDDR is used during dynamic relaxation.</doc>
  <card name="1">
    <field name="LCID" type="int" width="10" required="true"/>
    <field name="SF" type="real" width="10" default="1.0"/>
    <field name="LCIDDR" type="int" width="10" default="0" support="ignored" doc="dynamic relaxation is not simulated"/>
    <field name="XC" type="real" width="10" default="0.0" doc="centre of rotation for angular body loads: no effect here (as in LS-DYNA)"/>
    <field name="YC" type="real" width="10" default="0.0"/>
    <field name="ZC" type="real" width="10" default="0.0"/>
    <field name="CID" type="int" width="10" default="0"/>
  </card>
</keyword>
