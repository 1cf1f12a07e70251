<keyword name="*CONTROL_IMPLICIT_DYNAMICS" support="parsed">
  <doc>Implicit static/dynamic switch and Newmark/HHT/Bathe constants. Card 2 is read only when ALPHA &lt;= -1.</doc>
  <card name="1">
    <field name="IMASS" type="int" width="10" default="0"/>
    <field name="GAMMA" type="real" width="10" default="0.5"/>
    <field name="BETA" type="real" width="10" default="0.25"/>
    <field name="TDYBIR" type="real" width="10" default="0.0"/>
    <field name="TDYDTH" type="real" width="10" default="1.0e28"/>
    <field name="TDYBUR" type="real" width="10" default="1.0e28"/>
    <field name="IRATE" type="int" width="10" default="0"/>
    <field name="ALPHA" type="real" width="10" default="0.0"/>
  </card>
  <card name="2" when="ALPHA &lt;= -1">
    <field name="PSID" type="int" width="10"/>
    <field name="ANGLE" type="real" width="10" default="90.0"/>
  </card>
</keyword>
