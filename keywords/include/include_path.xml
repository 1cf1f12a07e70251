<keyword name="*INCLUDE_PATH" support="simulated">
  <doc>Adds directories to the search path for include files, one per line.</doc>
  <repeat name="paths">
    <card name="path" fixed_width="true">
      <field name="FILENAME" type="string" width="80" doc="directory"/>
    </card>
  </repeat>
</keyword>
