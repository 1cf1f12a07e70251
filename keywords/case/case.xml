<keyword name="*CASE" support="parsed">
  <doc>Defines a case (job) for a multi-case run: case ID, job name, then command-line style lines. Layout not verified.</doc>
  <card name="1">
    <field name="CASEID" type="int" width="10" required="true"/>
    <field name="JOBID" type="string" width="70"/>
  </card>
  <repeat name="commands">
    <card name="command" fixed_width="true">
      <field name="COMMANDS" type="string" width="80"/>
    </card>
  </repeat>
</keyword>
