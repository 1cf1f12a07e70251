<keyword name="*CASE_END" support="parsed">
  <doc>Ends a *CASE_BEGIN_n block; the numeric suffix is the case ID.</doc>
</keyword>
