<keyword name="*CONTROL_IMPLICIT_GENERAL" support="parsed">
  <doc>Implicit/explicit switch (IMFLAG), initial step DT0 and element formulation switches for implicit runs.</doc>
  <card name="1">
    <field name="IMFLAG" type="int" width="10" default="0"/>
    <field name="DT0" type="real" width="10"/>
    <field name="IMFORM" type="int" width="10" default="2"/>
    <field name="NSBS" type="int" width="10" default="1"/>
    <field name="IGS" type="int" width="10" default="2"/>
    <field name="CNSTN" type="int" width="10" default="0"/>
    <field name="FORM" type="int" width="10" default="0"/>
    <field name="ZERO_V" type="int" width="10" default="0"/>
  </card>
</keyword>
