<keyword name="*CONTROL_STRUCTURED" support="parsed">
  <doc>Asks for a structured-input (.str) file; no cards.</doc>
  <option name="TERM"/>
</keyword>
