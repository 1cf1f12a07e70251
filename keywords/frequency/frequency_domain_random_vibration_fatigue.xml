<keyword name="*FREQUENCY_DOMAIN_RANDOM_VIBRATION_FATIGUE" support="parsed">
  <doc>Random vibration and fatigue: modes, damping, PSD loading, fatigue settings, then S-N curve assignments one per line. Only one loading line is modelled.</doc>
  <card name="1">
    <field name="MDMIN" type="int" width="10"/>
    <field name="MDMAX" type="int" width="10"/>
    <field name="FNMIN" type="real" width="10"/>
    <field name="FNMAX" type="real" width="10"/>
    <field name="RESTRT" type="int" width="10" default="0"/>
    <unused width="10"/>
    <field name="RESTRM" type="int" width="10" default="0"/>
  </card>
  <card name="2">
    <field name="DAMPF" type="real" width="10" default="0.0"/>
    <field name="LCDAM" type="int" width="10" default="0"/>
    <field name="LCTYP" type="int" width="10" default="0"/>
    <field name="DMPMAS" type="real" width="10" default="0.0"/>
    <field name="DMPSTF" type="real" width="10" default="0.0"/>
    <field name="DMPTYP" type="int" width="10" default="0"/>
  </card>
  <card name="3">
    <field name="VAFLAG" type="int" width="10" default="0"/>
    <field name="METHOD" type="int" width="10" default="0"/>
    <field name="UNIT" type="int" width="10" default="0"/>
    <field name="UMLT" type="real" width="10"/>
    <field name="VAPSD" type="int" width="10" default="0"/>
    <field name="VARMS" type="int" width="10" default="0"/>
    <field name="NAPSD" type="int" width="10" default="1"/>
    <field name="NCPSD" type="int" width="10" default="0"/>
  </card>
  <card name="4">
    <field name="LDTYP" type="int" width="10" default="0"/>
    <field name="IPANELU" type="int" width="10"/>
    <field name="IPANELV" type="int" width="10"/>
    <field name="TEMPER" type="real" width="10"/>
    <unused width="10"/>
    <field name="DSFLAG" type="int" width="10" default="0"/>
  </card>
  <card name="5">
    <field name="SID" type="int" width="10"/>
    <field name="STYPE" type="int" width="10" default="0"/>
    <field name="DOF" type="int" width="10"/>
    <field name="LDPSD" type="int" width="10"/>
    <field name="LDVEL" type="int" width="10"/>
    <field name="LDFLW" type="int" width="10"/>
    <field name="LDSPN" type="int" width="10"/>
    <field name="CID" type="int" width="10"/>
  </card>
  <card name="6">
    <field name="MFTG" type="int" width="10" default="0"/>
    <field name="NFTG" type="int" width="10" default="1"/>
    <field name="SNTYPE" type="int" width="10" default="0"/>
    <field name="TEXPOS" type="real" width="10"/>
    <field name="STRSF" type="real" width="10" default="1.0"/>
    <field name="INFTG" type="int" width="10" default="0"/>
  </card>
  <repeat name="sn_curves">
    <card name="sn">
      <field name="PID" type="int" width="10"/>
      <field name="LCID" type="int" width="10"/>
      <field name="PTYPE" type="int" width="10" default="0"/>
      <field name="LTYPE" type="int" width="10" default="0"/>
      <field name="A" type="real" width="10"/>
      <field name="B" type="real" width="10"/>
      <field name="STHRES" type="real" width="10"/>
      <field name="SNLIMT" type="int" width="10" default="0"/>
    </card>
  </repeat>
</keyword>
