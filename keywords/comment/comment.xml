<keyword name="*COMMENT" support="simulated">
  <doc>Free text up to the next keyword line; the deck reader skips it.</doc>
</keyword>
