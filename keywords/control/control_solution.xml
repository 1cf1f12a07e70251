<keyword name="*CONTROL_SOLUTION" support="parsed">
  <doc>Analysis type (SOLN 0 structural, 1 thermal, 2 coupled) and curve discretisation LCINT.</doc>
  <card name="1">
    <field name="SOLN" type="int" width="10" default="0"/>
    <field name="NLQ" type="int" width="10"/>
    <field name="ISNAN" type="int" width="10" default="0"/>
    <field name="LCINT" type="int" width="10" default="100"/>
    <field name="LCACC" type="int" width="10" default="0"/>
    <field name="NCDCF" type="int" width="10" default="1"/>
    <field name="NOCOPY" type="int" width="10" default="0"/>
    <field name="CRVP" type="int" width="10" default="0"/>
  </card>
</keyword>
