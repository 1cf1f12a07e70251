<keyword name="*MAT_RIGID" support="simulated" id_pool="material">
  <doc>Rigid body material. E and PR are used for contact stiffness only. CMO selects constraints on the centre of mass (+1 global, -1 local; CON1 and CON2 translational and rotational codes or, for CMO -1, coordinate system and DOF mask). Card 3 sets output/local vectors.</doc>
  <alias name="*MAT_020"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10" required="true"/>
    <field name="E" type="real" width="10"/>
    <field name="PR" type="real" width="10"/>
    <field name="N" type="real" width="10" default="0.0" support="ignored"/>
    <field name="COUPLE" type="real" width="10" default="0.0" support="ignored"/>
    <field name="M" type="real" width="10" default="0.0" support="ignored"/>
    <field name="ALIAS" type="string" width="10" support="ignored"/>
  </card>
  <card name="2" optional="true">
    <field name="CMO" type="real" width="10" default="0.0" simulated="0 1 -1" doc="+1 global and -1 global-axis mask (CON2) constraints on the centre of mass; +-2 (constraint point) is not simulated"/>
    <field name="CON1" type="real" width="10" default="0.0"/>
    <field name="CON2" type="real" width="10" default="0.0"/>
    <field name="SPCNID" type="int" width="10" doc="abs(CMO)=2: node giving the constraint point (not simulated)" support="ignored"/>
    <field name="XSPC" type="real" width="10" support="ignored"/>
    <field name="YSPC" type="real" width="10" support="ignored"/>
    <field name="ZSPC" type="real" width="10" support="ignored"/>
  </card>
  <card name="3" optional="true">
    <field name="LCO" type="real" width="10" doc="local output system ID, or A1 of vector a (not simulated: rbdout is written in global axes)" support="ignored"/>
    <field name="A2" type="real" width="10" support="ignored"/>
    <field name="A3" type="real" width="10" support="ignored"/>
    <field name="V1" type="real" width="10" support="ignored"/>
    <field name="V2" type="real" width="10" support="ignored"/>
    <field name="V3" type="real" width="10" support="ignored"/>
    <field name="BNDLCO" type="real" width="10" default="0.0" allowed="0.0 1.0" doc="flag 0/1; decks write it as a real" support="ignored"/>
  </card>
</keyword>
