<keyword name="*CONTROL_IMPLICIT_SOLVER" support="parsed">
  <doc>Linear equation solver for implicit runs; cards 2 and 3 may be omitted.</doc>
  <card name="1">
    <field name="LSOLVR" type="int" width="10" default="2"/>
    <field name="LPRINT" type="int" width="10" default="0" allowed="0 1 2 3"/>
    <field name="NEGEV" type="int" width="10" default="2" allowed="0 1 2"/>
    <field name="ORDER" type="int" width="10" default="0" allowed="0 1 2 4"/>
    <field name="DRCM" type="int" width="10" default="4" allowed="0 1 2 3 4"/>
    <field name="DRCPRM" type="real" width="10"/>
    <field name="AUTOSPC" type="int" width="10" default="1" allowed="0 1 2"/>
    <field name="AUTOTOL" type="real" width="10"/>
  </card>
  <card name="2" optional="true">
    <field name="LCPACK" type="int" width="10" default="2" allowed="0 2 3"/>
    <field name="MTXDMP" type="int" width="10" default="0"/>
    <field name="IPARM1" type="int" width="10" default="500"/>
    <field name="RPARM1" type="real" width="10" default="1.0e-9"/>
    <field name="RPARM2" type="real" width="10" default="0.001"/>
    <unused width="20"/>
    <field name="RPARM5" type="real" width="10" default="0.0"/>
  </card>
  <card name="3" optional="true">
    <field name="EMXDMP" type="int" width="10" default="0"/>
    <field name="RDCMEM" type="real" width="10" default="0.85"/>
    <field name="ABSMEM" type="real" width="10"/>
  </card>
</keyword>
