<keyword name="*CONTROL_IMPLICIT_SOLUTION" support="parsed">
  <doc>Nonlinear implicit solver and convergence tolerances. Card 2.1 (maximum-norm tolerances) is read only when DNORM &lt; 0; later cards (arc length, line search) may be omitted.</doc>
  <card name="1">
    <field name="NSOLVR" type="int" width="10" default="12"/>
    <field name="ILIMIT" type="int" width="10" default="11"/>
    <field name="MAXREF" type="int" width="10" default="15"/>
    <field name="DCTOL" type="real" width="10" default="0.001"/>
    <field name="ECTOL" type="real" width="10" default="0.01"/>
    <field name="RCTOL" type="real" width="10" default="1.0e10"/>
    <field name="LSTOL" type="real" width="10" default="0.9"/>
    <field name="ABSTOL" type="real" width="10" default="1.0e-10"/>
  </card>
  <card name="2" optional="true">
    <field name="DNORM" type="int" width="10" default="2"/>
    <field name="DIVERG" type="int" width="10" default="1" allowed="0 1 2"/>
    <field name="ISTIF" type="int" width="10" default="1"/>
    <field name="NLPRINT" type="int" width="10" default="0" allowed="0 1 2 3"/>
    <field name="NLNORM" type="real" width="10" default="2.0"/>
    <field name="D3ITCTL" type="int" width="10" default="0"/>
    <field name="CPCHK" type="int" width="10" default="0" allowed="0 1"/>
  </card>
  <card name="2.1" when="DNORM &lt; 0">
    <field name="DMTOL" type="real" width="10" default="0.0"/>
    <field name="EMTOL" type="real" width="10" default="0.0"/>
    <field name="RMTOL" type="real" width="10" default="0.0"/>
    <unused width="10"/>
    <field name="NTTOL" type="real" width="10" default="0.0"/>
    <field name="NRTOL" type="real" width="10" default="0.0"/>
    <field name="RTTOL" type="real" width="10" default="0.0"/>
    <field name="RRTOL" type="real" width="10" default="0.0"/>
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
  <card name="4" optional="true">
    <field name="LSMTD" type="int" width="10" default="4"/>
    <field name="LSDIR" type="int" width="10" default="2"/>
    <field name="IRAD" type="real" width="10" default="0.0"/>
    <field name="SRAD" type="real" width="10" default="0.0"/>
    <field name="AWGT" type="real" width="10" default="0.0"/>
    <field name="SRED" type="real" width="10" default="0.0"/>
    <field name="KSSIZE" type="int" width="10" default="10"/>
  </card>
</keyword>
