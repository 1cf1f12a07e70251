<keyword name="*INCLUDE" support="simulated">
  <doc>Reads other keyword files at this point, one file name per line. A name longer than the card continues on the next line when the line ends with ' +' (deck reader).</doc>
  <repeat name="files">
    <card name="file" fixed_width="true">
      <field name="FILENAME" type="string" width="80" required="true"/>
    </card>
  </repeat>
</keyword>
