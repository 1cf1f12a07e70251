<keyword name="*DEFINE_SPH_MESH_BOX" support="simulated">
  <doc>Generates SPH particles of part IPID at the cell centres of an NX x NY x NZ grid over the box XMIN..XMIN+XLEN (y, z alike); each particle has the mass of its cell (part density x cell volume; per unit thickness in 2-D, where NZ = 1 and z = ZMIN + ZLEN/2). Node and particle IDs continue after the largest node or element ID of the deck, box after box in deck order, x fastest, then y, then z (docs/input-format.md). IDSEG/SFSP (removal by a segment set) are read but not simulated.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="XMIN" type="real" width="10" default="0.0"/>
    <field name="YMIN" type="real" width="10" default="0.0"/>
    <field name="ZMIN" type="real" width="10" default="0.0"/>
    <field name="XLEN" type="real" width="10" default="0.0"/>
    <field name="YLEN" type="real" width="10" default="0.0"/>
    <field name="ZLEN" type="real" width="10" default="0.0"/>
  </card>
  <card name="2">
    <field name="IPID" type="int" width="10" required="true"/>
    <field name="NX" type="int" width="10" default="0"/>
    <field name="NY" type="int" width="10" default="0"/>
    <field name="NZ" type="int" width="10" default="0"/>
    <unused width="10"/>
    <field name="IDSEG" type="int" width="10" default="0"/>
    <field name="SFSP" type="real" width="10" default="0.0" support="ignored"/>
  </card>
</keyword>
