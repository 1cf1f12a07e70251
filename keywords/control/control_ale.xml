<keyword name="*CONTROL_ALE" support="parsed">
  <doc>ALE advection and smoothing controls (advection cycles, method, smoothing weights, coupling and pressure reference). Cards 2-4 may be omitted. Defaults not verified.</doc>
  <card name="1">
    <field name="DCT" type="int" width="10" default="1"/>
    <field name="NADV" type="int" width="10" default="1"/>
    <field name="METH" type="int" width="10" default="1"/>
    <field name="AFAC" type="real" width="10" default="0.0"/>
    <field name="BFAC" type="real" width="10" default="0.0"/>
    <field name="CFAC" type="real" width="10" default="0.0"/>
    <field name="DFAC" type="real" width="10" default="0.0"/>
    <field name="EFAC" type="real" width="10" default="0.0"/>
  </card>
  <card name="2" optional="true">
    <field name="START" type="real" width="10" default="0.0"/>
    <field name="END" type="real" width="10" default="1.0e20"/>
    <field name="AAFAC" type="real" width="10" default="1.0"/>
    <field name="VFACT" type="real" width="10" default="1.0e-6"/>
    <field name="PRIT" type="int" width="10" default="0"/>
    <field name="EBC" type="int" width="10" default="0"/>
    <field name="PREF" type="real" width="10" default="0.0"/>
    <field name="NSIDEBC" type="int" width="10" default="0"/>
  </card>
  <card name="3" optional="true">
    <field name="NCPL" type="int" width="10" default="1"/>
    <field name="NBKT" type="int" width="10" default="50"/>
    <field name="IMASCL" type="int" width="10" default="0"/>
    <field name="CHECKR" type="real" width="10" default="0.0"/>
    <field name="BEAMIN" type="real" width="10" default="0.0"/>
    <field name="MMGPREF" type="int" width="10" default="0"/>
    <field name="PDIFMX" type="real" width="10" default="0.0"/>
    <field name="DTMUFAC" type="real" width="10" default="0.0"/>
  </card>
  <card name="4" optional="true">
    <field name="OPTIMPP" type="int" width="10" default="0"/>
    <field name="IALEDR" type="int" width="10" default="0"/>
    <field name="BNDFLX" type="int" width="10" default="0"/>
    <field name="MINMAS" type="real" width="10" default="1.0e-5"/>
  </card>
</keyword>
