<keyword name="*CONTROL_IMPLICIT_NONLINEAR" support="parsed">
  <doc>Older name of the nonlinear implicit solver controls; column names checked against deck headers, defaults taken from *CONTROL_IMPLICIT_SOLUTION and not verified.</doc>
  <card name="1">
    <field name="NSOLVR" type="int" width="10" default="2"/>
    <field name="ILIMIT" type="int" width="10" default="11"/>
    <field name="MAXREF" type="int" width="10" default="15"/>
    <field name="DCTOL" type="real" width="10" default="0.001"/>
    <field name="ECTOL" type="real" width="10" default="0.01"/>
    <unused width="10"/>
    <field name="LSTOL" type="real" width="10" default="0.9"/>
    <field name="RSSF" type="real" width="10"/>
  </card>
  <card name="2" optional="true">
    <field name="DNORM" type="int" width="10" default="2"/>
    <field name="DIVERG" type="int" width="10" default="1"/>
    <field name="ISTIF" type="int" width="10" default="1"/>
    <field name="NLPRINT" type="int" width="10" default="0"/>
  </card>
  <card name="3" optional="true">
    <field name="ARCCTL" type="int" width="10" default="0"/>
    <field name="ARCDIR" type="int" width="10" default="0"/>
    <field name="ARCLEN" type="real" width="10" default="0.0"/>
    <field name="ARCMTH" type="int" width="10" default="1"/>
    <field name="ARCDMP" type="int" width="10" default="2"/>
    <field name="ARCPSI" type="real" width="10" default="0.0"/>
    <field name="ARCALF" type="real" width="10" default="0.0"/>
    <field name="ARCTIM" type="real" width="10" default="0.0"/>
  </card>
</keyword>
