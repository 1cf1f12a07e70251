<keyword name="*CONTROL_IMPLICIT_EIGENVALUE" support="parsed">
  <doc>Eigenvalue extraction: number of modes, interval and method (EIGMTH). Card 2 may be omitted; cards 3-5 are read only for EIGMTH 101 (MCMS), 102 (LOBPCG) and 111 (sectoral symmetry). Further method-specific cards are not modelled.</doc>
  <card name="1">
    <field name="NEIG" type="int" width="10"/>
    <field name="CENTER" type="real" width="10" default="0.0"/>
    <field name="LFLAG" type="int" width="10" default="0" allowed="0 1"/>
    <field name="LFTEND" type="real" width="10" default="-1.0e29"/>
    <field name="RFLAG" type="int" width="10" default="0" allowed="0 1"/>
    <field name="RHTEND" type="real" width="10" default="1.0e29"/>
    <field name="EIGMTH" type="int" width="10" default="2"/>
    <field name="SHFSCL" type="real" width="10" default="0.0"/>
  </card>
  <card name="2" optional="true">
    <field name="ISOLID" type="int" width="10" default="0"/>
    <field name="IBEAM" type="int" width="10" default="0"/>
    <field name="ISHELL" type="int" width="10" default="0"/>
    <field name="ITSHELL" type="int" width="10" default="0"/>
    <field name="MSTRES" type="int" width="10" default="0" allowed="0 1"/>
    <field name="EVDUMP" type="int" width="10" default="0"/>
    <field name="MSTRSCL" type="real" width="10" default="0.001"/>
  </card>
  <card name="mcms" when="EIGMTH == 101">
    <unused width="20"/>
    <field name="IPARM3" type="int" width="10"/>
    <unused width="40"/>
    <field name="RPARM4" type="real" width="10"/>
  </card>
  <card name="lobpcg" when="EIGMTH == 102">
    <field name="IPARM1" type="int" width="10" default="100"/>
    <field name="IPARM2" type="int" width="10"/>
    <field name="IPARM3" type="int" width="10"/>
    <field name="IPARM4" type="int" width="10" default="1500"/>
    <field name="RPARM1" type="real" width="10" default="4.0"/>
    <unused width="20"/>
    <field name="RPARM4" type="real" width="10" default="0.0"/>
  </card>
  <card name="sectoral" when="EIGMTH == 111">
    <field name="IPARM1" type="int" width="10" default="100"/>
    <field name="IPARM2" type="int" width="10" default="100"/>
    <field name="IPARM3" type="int" width="10"/>
    <unused width="10"/>
    <field name="RPARM1" type="real" width="10" default="1.0e-11"/>
    <field name="RPARM2" type="real" width="10" default="0.0001"/>
    <unused width="10"/>
    <field name="RPARM4" type="real" width="10" default="0.0"/>
  </card>
</keyword>
