<keyword name="*PARAMETER_DUPLICATION" support="simulated">
  <doc>Policy when a parameter is defined again. It applies to the definitions after this keyword. DFLAG: 1 warn and keep the first definition (default), 2 warn and take the new one, 3 error, 4 take the new one silently, 5 keep the first silently.</doc>
  <card name="1">
    <field name="DFLAG" type="int" width="10" default="1" allowed="0 1 2 3 4 5"/>
  </card>
</keyword>
