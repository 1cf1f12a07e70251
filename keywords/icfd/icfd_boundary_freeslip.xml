<keyword name="*ICFD_BOUNDARY_FREESLIP" support="parsed">
  <doc>Free-slip boundary on ICFD surface part PID.</doc>
  <card name="1">
    <field name="PID" type="int" width="10" required="true"/>
  </card>
</keyword>
