<keyword name="*MAT_THERMAL_CWM" support="parsed" id_pool="material">
  <doc>Thermal material for welding (temperature-dependent heat capacity and conductivity curves, ghost values). Defaults not verified.</doc>
  <alias name="*MAT_T07"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="TMID" type="int" width="10" required="true"/>
    <field name="TRO" type="real" width="10"/>
    <field name="TGRLC" type="real" width="10"/>
    <field name="TGMULT" type="real" width="10"/>
    <field name="HDEAD" type="real" width="10"/>
    <field name="TDEAD" type="real" width="10"/>
    <field name="TLAT" type="real" width="10"/>
    <field name="HLAT" type="real" width="10"/>
  </card>
  <card name="2">
    <field name="LCHC" type="int" width="10"/>
    <field name="LCTC" type="int" width="10"/>
    <field name="TLSTART" type="real" width="10"/>
    <field name="TLEND" type="real" width="10"/>
    <field name="TISTART" type="real" width="10"/>
    <field name="TIEND" type="real" width="10"/>
    <field name="HGHOST" type="real" width="10"/>
    <field name="TGHOST" type="real" width="10"/>
  </card>
</keyword>
