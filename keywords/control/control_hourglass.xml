<keyword name="*CONTROL_HOURGLASS" support="simulated">
  <doc>Default hourglass type and coefficient for parts without *HOURGLASS. IHQ blank means 1.</doc>
  <card name="1">
    <field name="IHQ" type="int" width="10" default="1"/>
    <field name="QH" type="real" width="10" default="0.1"/>
  </card>
</keyword>
