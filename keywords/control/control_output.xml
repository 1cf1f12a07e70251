<keyword name="*CONTROL_OUTPUT" support="parsed">
  <doc>Printed-output and ASCII-file settings; cards 2 to 6 may be omitted.</doc>
  <card name="1">
    <field name="NPOPT" type="int" width="10" default="0"/>
    <field name="NEECHO" type="int" width="10" default="0"/>
    <field name="NREFUP" type="int" width="10" default="0"/>
    <field name="IACCOP" type="int" width="10" default="0"/>
    <field name="OPIFS" type="real" width="10" default="0.0"/>
    <field name="IPNINT" type="int" width="10" default="0"/>
    <field name="IKEDIT" type="int" width="10" default="100"/>
    <field name="IFLUSH" type="int" width="10" default="5000"/>
  </card>
  <card name="2" optional="true">
    <field name="IPRTF" type="int" width="10" default="0" allowed="0 1 2 3"/>
    <field name="IERODE" type="int" width="10" default="0"/>
    <field name="TET10S8" type="int" width="10" default="2"/>
    <field name="MSGMAX" type="int" width="10" default="50"/>
    <field name="IPCURV" type="int" width="10" default="0"/>
    <field name="GMDT" type="real" width="10" default="0.0"/>
    <field name="IP1DBLT" type="int" width="10" default="0"/>
    <field name="EOCS" type="int" width="10" default="0"/>
  </card>
  <card name="3" optional="true">
    <field name="TOLEV" type="int" width="10" default="2"/>
    <field name="NEWLEG" type="int" width="10" default="0"/>
    <field name="FRFREQ" type="int" width="10" default="1"/>
    <field name="MINFO" type="int" width="10" default="0"/>
    <field name="SOLSIG" type="int" width="10" default="0"/>
    <field name="MSGFLG" type="int" width="10" default="0"/>
    <field name="CDETOL" type="real" width="10" default="10.0"/>
    <field name="IGEOM" type="int" width="10" default="1"/>
  </card>
  <card name="4" optional="true">
    <field name="PHSCHNG" type="int" width="10" default="0"/>
    <field name="DEMDEN" type="int" width="10" default="0"/>
    <field name="ICRFILE" type="int" width="10" default="0"/>
    <field name="SPC2BND" type="int" width="10"/>
    <field name="PENOUT" type="int" width="10" default="0"/>
    <field name="SHLSIG" type="int" width="10" default="0"/>
    <field name="HISNOUT" type="int" width="10" default="0"/>
    <field name="ENGOUT" type="int" width="10" default="0"/>
  </card>
  <card name="5" optional="true">
    <field name="INSF" type="int" width="10" default="0"/>
    <field name="ISOLSF" type="int" width="10" default="0"/>
    <field name="IBSF" type="int" width="10" default="0"/>
    <field name="ISSF" type="int" width="10" default="0"/>
    <field name="MLKBAG" type="int" width="10" default="0"/>
    <field name="KINENG" type="int" width="10" default="0"/>
    <field name="ISFCNT" type="int" width="10" default="1"/>
  </card>
  <card name="6" optional="true">
    <field name="IELOGKEY" type="int" width="10" default="0"/>
    <field name="IELOGINI" type="int" width="10" default="0"/>
    <field name="IELOGSOL" type="int" width="10" default="0"/>
  </card>
</keyword>
