<keyword name="*CONTROL_MPP_IO_NODUMP" support="parsed">
  <doc>MPP: suppress restart dump files; no cards.</doc>
</keyword>
