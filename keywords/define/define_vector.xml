<keyword name="*DEFINE_VECTOR" support="simulated" id_pool="vector">
  <doc>Vector from tail (XT,YT,ZT) to head (XH,YH,ZH) in coordinate system CID.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="VID" type="int" width="10" required="true"/>
    <field name="XT" type="real" width="10" default="0.0"/>
    <field name="YT" type="real" width="10" default="0.0"/>
    <field name="ZT" type="real" width="10" default="0.0"/>
    <field name="XH" type="real" width="10" default="0.0"/>
    <field name="YH" type="real" width="10" default="0.0"/>
    <field name="ZH" type="real" width="10" default="0.0"/>
    <field name="CID" type="int" width="10" default="0"/>
  </card>
</keyword>
