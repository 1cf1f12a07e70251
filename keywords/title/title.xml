<keyword name="*TITLE" support="simulated">
  <doc>Job title written into output headers.</doc>
  <card name="title" fixed_width="true">
    <field name="TITLE" type="string" width="80"/>
  </card>
</keyword>
