<keyword name="*CONSTRAINED_JOINT_STIFFNESS_GENERALIZED" support="parsed">
  <doc>Rotational stiffness, damping and stops of a joint in local systems CIDA/CIDB.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="JSID" type="int" width="10" required="true"/>
    <field name="PIDA" type="int" width="10"/>
    <field name="PIDB" type="int" width="10"/>
    <field name="CIDA" type="int" width="10"/>
    <field name="CIDB" type="int" width="10"/>
    <field name="JID" type="int" width="10"/>
  </card>
  <card name="2" optional="true">
    <field name="LCIDPH" type="int" width="10" default="0"/>
    <field name="LCIDT" type="int" width="10" default="0"/>
    <field name="LCIDPS" type="int" width="10" default="0"/>
    <field name="DLCIDPH" type="int" width="10" default="0"/>
    <field name="DLCIDT" type="int" width="10" default="0"/>
    <field name="DLCIDPS" type="int" width="10" default="0"/>
  </card>
  <card name="3" optional="true">
    <field name="ESPH" type="real" width="10" default="0.0"/>
    <field name="FMPH" type="real" width="10" default="0.0"/>
    <field name="EST" type="real" width="10" default="0.0"/>
    <field name="FMT" type="real" width="10" default="0.0"/>
    <field name="ESPS" type="real" width="10" default="0.0"/>
    <field name="FMPS" type="real" width="10" default="0.0"/>
  </card>
  <card name="4" optional="true">
    <field name="NSABPH" type="real" width="10"/>
    <field name="PSABPH" type="real" width="10"/>
    <field name="NSABT" type="real" width="10"/>
    <field name="PSABT" type="real" width="10"/>
    <field name="NSABPS" type="real" width="10"/>
    <field name="PSABPS" type="real" width="10"/>
  </card>
</keyword>
