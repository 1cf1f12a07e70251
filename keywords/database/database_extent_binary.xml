<keyword name="*DATABASE_EXTENT_BINARY" support="parsed">
  <doc>Controls what d3plot contains (history variables, integration points, strain/stress/energy flags). Cards 2 to 4 may be omitted.</doc>
  <card name="1">
    <field name="NEIPH" type="int" width="10" default="0"/>
    <field name="NEIPS" type="int" width="10" default="0"/>
    <field name="MAXINT" type="int" width="10" default="3"/>
    <field name="STRFLG" type="int" width="10" default="0"/>
    <field name="SIGFLG" type="int" width="10" default="1"/>
    <field name="EPSFLG" type="int" width="10" default="1"/>
    <field name="RLTFLG" type="int" width="10" default="1"/>
    <field name="ENGFLG" type="int" width="10" default="1"/>
  </card>
  <card name="2" optional="true">
    <field name="CMPFLG" type="int" width="10" default="0" allowed="0 1"/>
    <field name="IEVERP" type="int" width="10" default="0" allowed="0 1"/>
    <field name="BEAMIP" type="int" width="10" default="0"/>
    <field name="DCOMP" type="int" width="10" default="1"/>
    <field name="SHGE" type="int" width="10" default="1" allowed="0 1 2"/>
    <field name="STSSZ" type="int" width="10" default="1" allowed="0 1 2 3"/>
    <field name="N3THDT" type="int" width="10" default="2" allowed="0 1 2"/>
    <field name="IALEMAT" type="int" width="10" default="1"/>
  </card>
  <card name="3" optional="true">
    <field name="NINTSLD" type="int" width="10" default="0"/>
    <field name="PKP_SEN" type="int" width="10" default="0" allowed="0 1"/>
    <field name="SCLP" type="real" width="10" default="1.0"/>
    <field name="HYDRO" type="int" width="10" default="0"/>
    <field name="MSSCL" type="int" width="10" default="0"/>
    <field name="THERM" type="int" width="10" default="0"/>
    <field name="INTOUT" type="string" width="10"/>
    <field name="NODOUT" type="string" width="10"/>
  </card>
  <card name="4" optional="true">
    <field name="DTDT" type="int" width="10" default="0"/>
    <field name="RESPLT" type="int" width="10" default="0"/>
    <field name="NEIPB" type="int" width="10"/>
    <field name="QUADSLD" type="int" width="10" default="0"/>
    <field name="CUBSLD" type="int" width="10" default="0"/>
    <field name="DELERES" type="int" width="10" default="0"/>
  </card>
</keyword>
