<keyword name="*MAT_CWM" support="parsed" id_pool="material">
  <doc>Computational welding mechanics material with ghost (inactive) properties; curves give E, PR, yield, hardening and expansion vs temperature. Card names from deck headers; defaults not verified.</doc>
  <alias name="*MAT_270"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10"/>
    <field name="LCEM" type="int" width="10"/>
    <field name="LCPR" type="int" width="10"/>
    <field name="LCSY" type="int" width="10"/>
    <field name="LCHR" type="int" width="10"/>
    <field name="LCAT" type="int" width="10"/>
    <field name="BETA" type="real" width="10"/>
  </card>
  <card name="2" optional="true">
    <field name="TASTART" type="real" width="10"/>
    <field name="TAEND" type="real" width="10"/>
    <field name="TLSTART" type="real" width="10"/>
    <field name="TLEND" type="real" width="10"/>
    <field name="EGHOST" type="real" width="10"/>
    <field name="PGHOST" type="real" width="10"/>
    <field name="AGHOST" type="real" width="10"/>
  </card>
  <card name="3" optional="true">
    <field name="T2PHASE" type="real" width="10"/>
    <field name="T1PHASE" type="real" width="10"/>
  </card>
</keyword>
