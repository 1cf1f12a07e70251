<keyword name="*CONTROL_DAMPING" support="parsed">
  <doc>Dynamic-relaxation style damping controls. Card 2 may be omitted.</doc>
  <card name="1">
    <field name="NRCYCK" type="int" width="10" default="250"/>
    <field name="DRTOL" type="real" width="10" default="0.001"/>
    <field name="DRFCTR" type="real" width="10" default="0.995"/>
    <field name="DRTERM" type="real" width="10"/>
    <field name="TSSFDR" type="real" width="10" default="0.0"/>
    <field name="IRELAL" type="int" width="10" default="0"/>
    <field name="EDTTL" type="real" width="10" default="0.04"/>
    <field name="IDRFLG" type="int" width="10" default="0"/>
  </card>
  <card name="2" optional="true">
    <field name="DRPSET" type="int" width="10" default="0"/>
  </card>
</keyword>
