<keyword name="*CONTROL_IMPLICIT_AUTO" support="parsed">
  <doc>Automatic implicit time-step control. Card 2 is read only when IAUTO=3.</doc>
  <card name="1">
    <field name="IAUTO" type="int" width="10" default="0"/>
    <field name="ITEOPT" type="int" width="10" default="11"/>
    <field name="ITEWIN" type="int" width="10" default="5"/>
    <field name="DTMIN" type="real" width="10"/>
    <field name="DTMAX" type="real" width="10"/>
    <field name="DTEXP" type="real" width="10"/>
    <field name="KFAIL" type="int" width="10"/>
    <field name="KCYCLE" type="int" width="10"/>
  </card>
  <card name="2" when="IAUTO == 3">
    <field name="HCMIN" type="real" width="10"/>
    <field name="HCMAX" type="real" width="10"/>
    <field name="HMMIN" type="real" width="10"/>
    <field name="HMMAX" type="real" width="10"/>
    <field name="HNTMAX" type="real" width="10"/>
    <field name="HNRMAX" type="real" width="10"/>
    <field name="HRTMAX" type="real" width="10"/>
    <field name="HRRMAX" type="real" width="10"/>
  </card>
</keyword>
