<keyword name="*MAT_FRAZER_NASH_RUBBER_MODEL" support="parsed" id_pool="material">
  <doc>Frazer-Nash rubber; card 3 fits constants from test data when given.</doc>
  <alias name="*MAT_031"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10"/>
    <field name="PR" type="real" width="10"/>
    <field name="C100" type="real" width="10"/>
    <field name="C200" type="real" width="10"/>
    <field name="C300" type="real" width="10"/>
    <field name="C400" type="real" width="10"/>
    <field name="C110" type="real" width="10"/>
  </card>
  <card name="2">
    <field name="C210" type="real" width="10"/>
    <field name="C010" type="real" width="10"/>
    <field name="C020" type="real" width="10"/>
    <field name="EXIT" type="real" width="10"/>
    <field name="EMAX" type="real" width="10"/>
    <field name="EMIN" type="real" width="10"/>
    <field name="REF" type="real" width="10" default="0.0"/>
  </card>
  <card name="3" optional="true">
    <field name="SGL" type="real" width="10"/>
    <field name="SW" type="real" width="10"/>
    <field name="ST" type="real" width="10"/>
    <field name="LCID" type="int" width="10"/>
  </card>
</keyword>
