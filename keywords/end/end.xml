<keyword name="*END" support="simulated">
  <doc>End of input; lines after it are not read.</doc>
</keyword>
