<keyword name="*PARAMETER" support="simulated">
  <doc>Named values for &amp;NAME references. First character of PRMRn gives the type (R real, I integer, C character); the name follows. Up to four pairs per line.</doc>
  <option name="LOCAL"/>
  <repeat name="pairs">
    <card name="pairs">
      <field name="PRMR1" type="string" width="10"/>
      <field name="VAL1" type="string" width="10"/>
      <field name="PRMR2" type="string" width="10"/>
      <field name="VAL2" type="string" width="10"/>
      <field name="PRMR3" type="string" width="10"/>
      <field name="VAL3" type="string" width="10"/>
      <field name="PRMR4" type="string" width="10"/>
      <field name="VAL4" type="string" width="10"/>
    </card>
  </repeat>
</keyword>
