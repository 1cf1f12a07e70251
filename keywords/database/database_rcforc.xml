<keyword name="*DATABASE_RCFORC" support="simulated">
  <doc>ASCII/binout output of contact resultant forces every DT.</doc>
  <card name="1">
    <field name="DT" type="real" width="10" default="0.0" doc="0 means no output"/>
    <field name="BINARY" type="int" width="10" default="0" allowed="0 1 2 3" doc="0 means the platform default"/>
    <field name="LCUR" type="int" width="10" default="0"/>
    <field name="IOOPT" type="int" width="10" default="1" allowed="0 1 2 3" doc="0 means 1"/>
  </card>
</keyword>
