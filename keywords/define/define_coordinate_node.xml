<keyword name="*DEFINE_COORDINATE_NODE" support="parsed" id_pool="coordinate">
  <doc>Local system from three nodes; FLAG=1 updates it with the nodes.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="CID" type="int" width="10" required="true"/>
    <field name="N1" type="int" width="10"/>
    <field name="N2" type="int" width="10"/>
    <field name="N3" type="int" width="10"/>
    <field name="FLAG" type="int" width="10" default="0"/>
    <field name="DIR" type="string" width="10"/>
  </card>
</keyword>
