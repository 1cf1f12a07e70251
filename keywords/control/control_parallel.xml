<keyword name="*CONTROL_PARALLEL" support="parsed">
  <doc>Shared-memory parallel settings: processors, right-hand sides, consistency flag (CONST 1 on, 2 off).</doc>
  <card name="1">
    <field name="NCPU" type="int" width="10" default="1"/>
    <field name="NUMRHS" type="int" width="10" default="0"/>
    <field name="CONST" type="int" width="10" default="2"/>
    <field name="PARA" type="int" width="10" default="0"/>
  </card>
</keyword>
