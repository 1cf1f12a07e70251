<keyword name="*FREQUENCY_DOMAIN_FRF" support="parsed">
  <doc>Frequency response function between excitation node N1 and response node N2 over FMIN-FMAX.</doc>
  <card name="1">
    <field name="N1" type="int" width="10"/>
    <field name="N1TYP" type="int" width="10" default="0"/>
    <field name="DOF1" type="int" width="10"/>
    <field name="VAD1" type="int" width="10"/>
    <field name="VID1" type="int" width="10" default="0"/>
    <field name="FNMAX" type="real" width="10"/>
    <field name="MDMIN" type="int" width="10" default="0"/>
    <field name="MDMAX" type="int" width="10" default="0"/>
  </card>
  <card name="2">
    <field name="DAMPF" type="real" width="10" default="0.0"/>
    <field name="LCDAM" type="int" width="10" default="0"/>
    <field name="LCTYP" type="int" width="10" default="0"/>
    <field name="DMPMAS" type="real" width="10" default="0.0"/>
    <field name="DMPSTF" type="real" width="10" default="0.0"/>
  </card>
  <card name="3">
    <field name="N2" type="int" width="10"/>
    <field name="N2TYP" type="int" width="10" default="0"/>
    <field name="DOF2" type="int" width="10"/>
    <field name="VAD2" type="int" width="10"/>
    <field name="VID2" type="int" width="10" default="0"/>
    <field name="RELATV" type="int" width="10" default="0"/>
  </card>
  <card name="4">
    <field name="FMIN" type="real" width="10"/>
    <field name="FMAX" type="real" width="10"/>
    <field name="NFREQ" type="int" width="10"/>
    <field name="FSPACE" type="int" width="10" default="0"/>
    <field name="LCFREQ" type="int" width="10"/>
    <field name="RESTRT" type="int" width="10" default="0"/>
    <field name="OUTPUT" type="int" width="10" default="0"/>
  </card>
</keyword>
