<keyword name="*CASE_BEGIN" support="parsed">
  <doc>Starts the keywords that apply only to the case whose ID is the numeric suffix (*CASE_BEGIN_n).</doc>
</keyword>
