<keyword name="*DEFINE_CONTACT_VOLUME" support="parsed">
  <doc>Region for contact (box TYPE 0, cylinder 1, sphere 2) in system CID, centred at XC,YC,ZC.</doc>
  <repeat name="volumes">
    <card name="1">
      <field name="CVID" type="int" width="10"/>
      <field name="CID" type="int" width="10" default="0"/>
      <field name="TYPE" type="int" width="10" default="0" allowed="0 1 2"/>
      <field name="XC" type="real" width="10" default="0.0"/>
      <field name="YC" type="real" width="10" default="0.0"/>
      <field name="ZC" type="real" width="10" default="0.0"/>
    </card>
    <card name="box" when="TYPE == 0">
      <field name="XMN" type="real" width="10" default="0.0"/>
      <field name="XMX" type="real" width="10" default="0.0"/>
      <field name="YMN" type="real" width="10" default="0.0"/>
      <field name="YMX" type="real" width="10" default="0.0"/>
      <field name="ZMN" type="real" width="10" default="0.0"/>
      <field name="ZMX" type="real" width="10" default="0.0"/>
    </card>
    <card name="cylinder" when="TYPE == 1">
      <field name="LENGTH" type="real" width="10" default="0.0"/>
      <field name="RINNER" type="real" width="10" default="0.0"/>
      <field name="ROUTER" type="real" width="10" default="0.0"/>
      <field name="D_ANGC" type="real" width="10" default="0.0"/>
    </card>
    <card name="sphere" when="TYPE == 2">
      <field name="RINNER" type="real" width="10" default="0.0"/>
      <field name="ROUTER" type="real" width="10" default="0.0"/>
      <field name="D_ANGS" type="real" width="10" default="0.0"/>
    </card>
  </repeat>
</keyword>
