<keyword name="*EOS_LINEAR_POLYNOMIAL" support="simulated" id_pool="eos">
  <doc>Polynomial EOS p = C0 + C1 mu + C2 mu^2 + C3 mu^3 + (C4 + C5 mu + C6 mu^2) E. V0 blank means 1.0.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="EOSID" type="int" width="10" required="true"/>
    <field name="C0" type="real" width="10" default="0.0"/>
    <field name="C1" type="real" width="10" default="0.0"/>
    <field name="C2" type="real" width="10" default="0.0"/>
    <field name="C3" type="real" width="10" default="0.0"/>
    <field name="C4" type="real" width="10" default="0.0"/>
    <field name="C5" type="real" width="10" default="0.0"/>
    <field name="C6" type="real" width="10" default="0.0"/>
  </card>
  <card name="2" optional="true">
    <field name="E0" type="real" width="10" default="0.0"/>
    <field name="V0" type="real" width="10" default="1.0"/>
  </card>
</keyword>
