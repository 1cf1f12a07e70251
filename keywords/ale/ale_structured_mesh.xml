<keyword name="*ALE_STRUCTURED_MESH" support="parsed">
  <doc>Structured ALE mesh generated from control points in x, y and z; nodes and elements numbered from NBID and EBID.</doc>
  <card name="1">
    <field name="MSHID" type="int" width="10" default="0"/>
    <field name="DPID" type="int" width="10"/>
    <field name="NBID" type="int" width="10" default="0"/>
    <field name="EBID" type="int" width="10" default="0"/>
    <unused width="30"/>
    <field name="TDEATH" type="real" width="10" default="1.0e16"/>
  </card>
  <card name="2">
    <field name="CPIDX" type="int" width="10"/>
    <field name="CPIDY" type="int" width="10"/>
    <field name="CPIDZ" type="int" width="10"/>
    <field name="NID0" type="int" width="10"/>
    <field name="LCSID" type="int" width="10"/>
  </card>
</keyword>
