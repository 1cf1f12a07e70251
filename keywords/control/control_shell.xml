<keyword name="*CONTROL_SHELL" support="parsed">
  <doc>Global shell settings; cards 2 to 5 may be omitted.</doc>
  <card name="1">
    <field name="WRPANG" type="real" width="10" default="20.0"/>
    <field name="ESORT" type="int" width="10" default="0"/>
    <field name="IRNXX" type="int" width="10" default="-1"/>
    <field name="ISTUPD" type="int" width="10" default="0"/>
    <field name="THEORY" type="int" width="10" default="2"/>
    <field name="BWC" type="int" width="10" default="2"/>
    <field name="MITER" type="int" width="10" default="1"/>
    <field name="PROJ" type="int" width="10" default="0"/>
  </card>
  <card name="2" optional="true">
    <field name="ROTASCL" type="real" width="10" default="1.0"/>
    <field name="INTGRD" type="int" width="10" default="0" allowed="0 1"/>
    <field name="LAMSHT" type="int" width="10" default="0"/>
    <field name="CSTYP6" type="int" width="10" default="1"/>
    <field name="THSHEL" type="int" width="10" default="0"/>
  </card>
  <card name="3" optional="true">
    <field name="PSTUPD" type="int" width="10" default="0"/>
    <field name="SIDT4TU" type="int" width="10" default="0"/>
    <field name="CNTCO" type="int" width="10" default="0"/>
    <field name="ITSFLG" type="int" width="10" default="0"/>
    <field name="IRQUAD" type="int" width="10" default="3"/>
    <field name="W-MODE" type="real" width="10"/>
    <field name="STRETCH" type="real" width="10"/>
    <field name="ICRQ" type="int" width="10" default="0"/>
  </card>
  <card name="4" optional="true">
    <field name="NFAIL1" type="int" width="10"/>
    <field name="NFAIL4" type="int" width="10"/>
    <field name="PSNFAIL" type="int" width="10" default="0"/>
    <field name="KEEPCS" type="int" width="10" default="0"/>
    <field name="DELFR" type="int" width="10" default="0"/>
    <field name="DRCPSID" type="int" width="10" default="0"/>
    <field name="DRCPRM" type="real" width="10" default="1.0"/>
    <field name="INTPERR" type="int" width="10" default="0"/>
  </card>
  <card name="5" optional="true">
    <field name="DRCMTH" type="int" width="10" default="0"/>
    <field name="LISPSID" type="int" width="10" default="0"/>
    <field name="NLOCDT" type="int" width="10" default="0"/>
    <field name="ISWSHL" type="int" width="10" default="0"/>
  </card>
</keyword>
