<keyword name="*INITIAL_VOID_PART" support="parsed">
  <doc>Parts initialised as void in ALE/Eulerian meshes, one per line.</doc>
  <repeat name="parts">
    <card name="1">
      <field name="PID" type="int" width="10"/>
    </card>
  </repeat>
</keyword>
