<keyword name="*DATABASE_NODAL_FORCE_GROUP" support="parsed">
  <doc>Node set whose nodal forces are written to nodfor.</doc>
  <repeat name="groups">
    <card name="1">
      <field name="NSID" type="int" width="10" required="true"/>
      <field name="CID" type="int" width="10" default="0"/>
    </card>
  </repeat>
</keyword>
