<keyword name="*DATABASE_FORMAT" support="parsed">
  <doc>Output format: IFORM 0 LS-DYNA, 1 ANSYS, 2 both; IBINARY 0 default word size, 1 32-bit.</doc>
  <card name="1">
    <field name="IFORM" type="int" width="10" default="0"/>
    <field name="IBINARY" type="int" width="10" default="0"/>
  </card>
</keyword>
