<keyword name="*KEYWORD" support="simulated">
  <doc>Start of a keyword deck. Memory size, LONG= and I10= tokens on the keyword line are read by the deck reader itself. The _ID option carries one line with a deck identifier.</doc>
  <option name="ID">
    <card name="id" fixed_width="true">
      <field name="ID" type="string" width="80" doc="identifier of the deck (layout not verified)"/>
    </card>
  </option>
</keyword>
