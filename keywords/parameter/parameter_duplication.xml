<keyword name="*PARAMETER_DUPLICATION" support="simulated">
  <doc>Policy when a parameter is defined again. DFLAG: 1 warn and keep the first value, 2 warn and take the new value, 3 keep the first value silently, 4 take the new value silently.</doc>
  <card name="1">
    <field name="DFLAG" type="int" width="10" default="1" allowed="0 1 2 3 4"/>
  </card>
</keyword>
