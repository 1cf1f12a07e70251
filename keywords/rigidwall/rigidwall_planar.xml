<keyword name="*RIGIDWALL_PLANAR" support="parsed">
  <doc>Planar rigid wall through (XT,YT,ZT) with normal towards (XH,YH,ZH), acting on the nodes of NSID (0: all). FINITE limits the wall, MOVING gives it mass and velocity.</doc>
  <option name="ID">
    <card name="id">
      <field name="RWID" type="int" width="10"/>
      <field name="HEADING" type="string" width="70"/>
    </card>
  </option>
  <option name="ORTHO"/>
  <option name="FINITE"/>
  <option name="MOVING"/>
  <option name="FORCES"/>
  <card name="1">
    <field name="NSID" type="int" width="10" default="0"/>
    <field name="NSIDEX" type="int" width="10" default="0"/>
    <field name="BOXID" type="int" width="10" default="0"/>
    <field name="OFFSET" type="real" width="10" default="0.0"/>
    <field name="BIRTH" type="real" width="10" default="0.0"/>
    <field name="DEATH" type="real" width="10" default="1.0e20"/>
    <field name="RWKSF" type="real" width="10" default="1.0"/>
  </card>
  <card name="2">
    <field name="XT" type="real" width="10" default="0.0"/>
    <field name="YT" type="real" width="10" default="0.0"/>
    <field name="ZT" type="real" width="10" default="0.0"/>
    <field name="XH" type="real" width="10" default="0.0"/>
    <field name="YH" type="real" width="10" default="0.0"/>
    <field name="ZH" type="real" width="10" default="0.0"/>
    <field name="FRIC" type="real" width="10" default="0.0"/>
    <field name="WVEL" type="real" width="10" default="0.0"/>
  </card>
  <card name="finite" when="OPTION(FINITE)">
    <field name="XHEV" type="real" width="10" default="0.0"/>
    <field name="YHEV" type="real" width="10" default="0.0"/>
    <field name="ZHEV" type="real" width="10" default="0.0"/>
    <field name="LENL" type="real" width="10"/>
    <field name="LENM" type="real" width="10"/>
  </card>
  <card name="moving" when="OPTION(MOVING)">
    <field name="MASS" type="real" width="10"/>
    <field name="V0" type="real" width="10"/>
  </card>
</keyword>
