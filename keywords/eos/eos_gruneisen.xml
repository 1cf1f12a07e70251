<keyword name="*EOS_GRUNEISEN" support="simulated" id_pool="eos">
  <doc>Mie-Gruneisen EOS with a cubic shock-velocity/particle-velocity fit (C, S1-S3), GAMAO and its volume correction A. E0 is internal energy per unit reference volume, V0 the initial relative volume (blank means 1.0).</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="EOSID" type="int" width="10" required="true"/>
    <field name="C" type="real" width="10"/>
    <field name="S1" type="real" width="10" default="0.0"/>
    <field name="S2" type="real" width="10" default="0.0"/>
    <field name="S3" type="real" width="10" default="0.0"/>
    <field name="GAMAO" type="real" width="10" default="0.0"/>
    <field name="A" type="real" width="10" default="0.0"/>
    <field name="E0" type="real" width="10" default="0.0"/>
  </card>
  <card name="2" optional="true">
    <field name="V0" type="real" width="10" default="1.0"/>
    <unused width="10"/>
    <field name="LCID" type="int" width="10" default="0"/>
  </card>
</keyword>
