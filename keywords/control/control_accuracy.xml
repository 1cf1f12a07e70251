<keyword name="*CONTROL_ACCURACY" support="parsed">
  <doc>Objective stress update and invariant node numbering.</doc>
  <card name="1">
    <field name="OSU" type="int" width="10" default="0" allowed="0 1"/>
    <field name="INN" type="int" width="10" default="1"/>
    <field name="PIDOS" type="int" width="10"/>
    <field name="IACC" type="int" width="10" default="0"/>
    <field name="EXACC" type="real" width="10" default="0.0"/>
    <field name="SRTFLG" type="int" width="10" default="0" allowed="0 1"/>
  </card>
</keyword>
