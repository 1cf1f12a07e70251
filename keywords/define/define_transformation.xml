<keyword name="*DEFINE_TRANSFORMATION" support="simulated" id_pool="transformation">
  <doc>Transformation for *INCLUDE_TRANSFORM: a sequence of operations (SCALE, ROTATE, TRANSL, ...), one per line.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="TRANID" type="int" width="10" required="true"/>
  </card>
  <repeat name="operations">
    <card name="op">
      <field name="OPTION" type="string" width="10"/>
      <field name="A1" type="real" width="10"/>
      <field name="A2" type="real" width="10"/>
      <field name="A3" type="real" width="10"/>
      <field name="A4" type="real" width="10"/>
      <field name="A5" type="real" width="10"/>
      <field name="A6" type="real" width="10"/>
      <field name="A7" type="real" width="10"/>
    </card>
  </repeat>
</keyword>
