<keyword name="*PARAMETER_EXPRESSION" support="simulated">
  <doc>Parameter whose value is an arithmetic expression of numbers, functions and other &amp;parameters.</doc>
  <option name="LOCAL"/>
  <repeat name="expressions">
    <card name="expression">
      <field name="PRMR" type="string" width="10"/>
      <field name="EXPRESSION" type="string" width="70"/>
    </card>
  </repeat>
</keyword>
