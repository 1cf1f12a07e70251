<keyword name="*MAT_ELASTIC_PLASTIC_HYDRO" support="parsed" id_pool="material">
  <doc>Elasto-plastic hydrodynamic material (with an EOS): yield from SIGY/EH or up to 16 (EPS, ES) points.</doc>
  <alias name="*MAT_010"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10"/>
    <field name="G" type="real" width="10"/>
    <field name="SIGY" type="real" width="10"/>
    <field name="EH" type="real" width="10"/>
    <field name="PC" type="real" width="10"/>
    <field name="FS" type="real" width="10"/>
    <field name="CHARL" type="real" width="10"/>
  </card>
  <card name="2" optional="true">
    <field name="EPS1" type="real" width="10"/>
    <field name="EPS2" type="real" width="10"/>
    <field name="EPS3" type="real" width="10"/>
    <field name="EPS4" type="real" width="10"/>
    <field name="EPS5" type="real" width="10"/>
    <field name="EPS6" type="real" width="10"/>
    <field name="EPS7" type="real" width="10"/>
    <field name="EPS8" type="real" width="10"/>
  </card>
  <card name="3" optional="true">
    <field name="EPS9" type="real" width="10"/>
    <field name="EPS10" type="real" width="10"/>
    <field name="EPS11" type="real" width="10"/>
    <field name="EPS12" type="real" width="10"/>
    <field name="EPS13" type="real" width="10"/>
    <field name="EPS14" type="real" width="10"/>
    <field name="EPS15" type="real" width="10"/>
    <field name="EPS16" type="real" width="10"/>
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
  <card name="5" optional="true">
    <field name="ES9" type="real" width="10"/>
    <field name="ES10" type="real" width="10"/>
    <field name="ES11" type="real" width="10"/>
    <field name="ES12" type="real" width="10"/>
    <field name="ES13" type="real" width="10"/>
    <field name="ES14" type="real" width="10"/>
    <field name="ES15" type="real" width="10"/>
    <field name="ES16" type="real" width="10"/>
  </card>
</keyword>
