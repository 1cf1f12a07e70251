<keyword name="*DEFINE_SPH_MASSFLOW_PLANE" support="parsed">
  <doc>Plane (segment set or part) through which SPH mass flow is measured for *DATABASE_SPHMASSFLOW.</doc>
  <repeat name="planes">
    <card name="1">
      <field name="PRTCLSID" type="int" width="10"/>
      <field name="SURFSID" type="int" width="10"/>
      <field name="PTYPE" type="int" width="10" default="0"/>
      <field name="STYPE" type="int" width="10" default="0"/>
    </card>
  </repeat>
</keyword>
