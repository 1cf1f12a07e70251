<keyword name="*INCLUDE_PATH_RELATIVE" support="simulated">
  <doc>As *INCLUDE_PATH, but each directory is taken relative to the directory of the file that holds this keyword.</doc>
  <repeat name="paths">
    <card name="path" fixed_width="true">
      <field name="FILENAME" type="string" width="80" doc="directory"/>
    </card>
  </repeat>
</keyword>
