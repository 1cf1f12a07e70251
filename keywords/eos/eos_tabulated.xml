<keyword name="*EOS_TABULATED" support="parsed" id_pool="eos">
  <doc>Tabulated EOS: ten volumetric strains EV, then C and T coefficients, five 16-wide values per line.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="EOSID" type="int" width="10" required="true"/>
    <field name="GAMA" type="real" width="10"/>
    <field name="E0" type="real" width="10"/>
    <field name="V0" type="real" width="10"/>
  </card>
  <card name="ev1">
    <field name="EV1" type="real" width="16"/>
    <field name="EV2" type="real" width="16"/>
    <field name="EV3" type="real" width="16"/>
    <field name="EV4" type="real" width="16"/>
    <field name="EV5" type="real" width="16"/>
  </card>
  <card name="ev2">
    <field name="EV6" type="real" width="16"/>
    <field name="EV7" type="real" width="16"/>
    <field name="EV8" type="real" width="16"/>
    <field name="EV9" type="real" width="16"/>
    <field name="EV10" type="real" width="16"/>
  </card>
  <card name="c1">
    <field name="C1" type="real" width="16"/>
    <field name="C2" type="real" width="16"/>
    <field name="C3" type="real" width="16"/>
    <field name="C4" type="real" width="16"/>
    <field name="C5" type="real" width="16"/>
  </card>
  <card name="c2">
    <field name="C6" type="real" width="16"/>
    <field name="C7" type="real" width="16"/>
    <field name="C8" type="real" width="16"/>
    <field name="C9" type="real" width="16"/>
    <field name="C10" type="real" width="16"/>
  </card>
  <card name="t1">
    <field name="T1" type="real" width="16"/>
    <field name="T2" type="real" width="16"/>
    <field name="T3" type="real" width="16"/>
    <field name="T4" type="real" width="16"/>
    <field name="T5" type="real" width="16"/>
  </card>
  <card name="t2">
    <field name="T6" type="real" width="16"/>
    <field name="T7" type="real" width="16"/>
    <field name="T8" type="real" width="16"/>
    <field name="T9" type="real" width="16"/>
    <field name="T10" type="real" width="16"/>
  </card>
</keyword>
