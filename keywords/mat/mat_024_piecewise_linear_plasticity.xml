<keyword name="*MAT_PIECEWISE_LINEAR_PLASTICITY" support="simulated" id_pool="material">
  <doc>Elasto-plastic material with a piecewise-linear hardening curve (LCSS, or EPS/ES points) and Cowper-Symonds or curve-based rate effects. FAIL is the failure plastic strain (blank: no failure).</doc>
  <alias name="*MAT_024"/>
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
    <field name="SIGY" type="real" width="10"/>
    <field name="ETAN" type="real" width="10" default="0.0"/>
    <field name="FAIL" type="real" width="10" default="1.0e21"/>
    <field name="TDEL" type="real" width="10" default="0.0" doc="elements whose step (TSSFAC x element step) falls below TDEL are deleted"/>
  </card>
  <card name="2" optional="true">
    <field name="C" type="real" width="10" default="0.0"/>
    <field name="P" type="real" width="10" default="0.0"/>
    <field name="LCSS" type="int" width="10" default="0"/>
    <field name="LCSR" type="int" width="10" default="0"/>
    <field name="VP" type="real" width="10" default="0.0" simulated="0 1" doc="0 scales the yield stress, 1 viscoplastic; -1 is not simulated"/>
    <unused width="10"/>
    <field name="RFILTF" type="real" width="10" support="ignored"/>
  </card>
  <card name="3" optional="true">
    <field name="EPS1" type="real" width="10"/>
    <field name="EPS2" type="real" width="10"/>
    <field name="EPS3" type="real" width="10"/>
    <field name="EPS4" type="real" width="10"/>
    <field name="EPS5" type="real" width="10"/>
    <field name="EPS6" type="real" width="10"/>
    <field name="EPS7" type="real" width="10"/>
    <field name="EPS8" type="real" width="10"/>
  </card>
  <card name="4" optional="true">
    <field name="ES1" type="real" width="10"/>
    <field name="ES2" type="real" width="10"/>
    <field name="ES3" type="real" width="10"/>
    <field name="ES4" type="real" width="10"/>
    <field name="ES5" type="real" width="10"/>
    <field name="ES6" type="real" width="10"/>
    <field name="ES7" type="real" width="10"/>
    <field name="ES8" type="real" width="10"/>
  </card>
</keyword>
