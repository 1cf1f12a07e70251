<keyword name="*FREQUENCY_DOMAIN_SSD" support="parsed">
  <doc>Steady-state dynamics: modes, damping and output, then one excitation per line. Names of card 3 columns 1-50 not verified.</doc>
  <card name="1">
    <field name="MDMIN" type="int" width="10"/>
    <field name="MDMAX" type="int" width="10"/>
    <field name="FNMIN" type="real" width="10"/>
    <field name="FNMAX" type="real" width="10"/>
    <field name="RESTMD" type="int" width="10" default="0"/>
    <field name="RESTDP" type="int" width="10" default="0"/>
    <field name="LCFLAG" type="int" width="10" default="0"/>
    <field name="RELATV" type="int" width="10" default="0"/>
  </card>
  <card name="2">
    <field name="DAMPF" type="real" width="10" default="0.0"/>
    <field name="LCDAM" type="int" width="10" default="0"/>
    <field name="LCTYP" type="int" width="10" default="0"/>
    <field name="DMPMAS" type="real" width="10" default="0.0"/>
    <field name="DMPSTF" type="real" width="10" default="0.0"/>
    <field name="DMPFLG" type="int" width="10" default="0"/>
  </card>
  <card name="3">
    <unused width="50"/>
    <field name="NOUT" type="int" width="10"/>
    <field name="NOTYP" type="int" width="10"/>
    <field name="NOVA" type="int" width="10"/>
  </card>
  <repeat name="excitations">
    <card name="excitation">
      <field name="NID" type="int" width="10"/>
      <field name="NTYP" type="int" width="10"/>
      <field name="DOF" type="int" width="10"/>
      <field name="VAD" type="int" width="10"/>
      <field name="LC1" type="int" width="10"/>
      <field name="LC2" type="int" width="10"/>
      <field name="LC3" type="int" width="10"/>
      <field name="VID" type="int" width="10"/>
    </card>
  </repeat>
</keyword>
