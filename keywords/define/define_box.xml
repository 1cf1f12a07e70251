<keyword name="*DEFINE_BOX" support="simulated" id_pool="box">
  <doc>Axis-aligned box by its coordinate bounds.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="BOXID" type="int" width="10" required="true"/>
    <field name="XMN" type="real" width="10" default="0.0"/>
    <field name="XMX" type="real" width="10" default="0.0"/>
    <field name="YMN" type="real" width="10" default="0.0"/>
    <field name="YMX" type="real" width="10" default="0.0"/>
    <field name="ZMN" type="real" width="10" default="0.0"/>
    <field name="ZMX" type="real" width="10" default="0.0"/>
  </card>
</keyword>
