<keyword name="*MAT_ELASTIC_PLASTIC_THERMAL" support="parsed" id_pool="material">
  <doc>Temperature-dependent elasto-plastic material: up to eight temperatures with E, PR, ALPHA, SIGY and ETAN at each.</doc>
  <alias name="*MAT_004"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10"/>
  </card>
  <card name="T">
    <field name="T1" type="real" width="10"/>
    <field name="T2" type="real" width="10"/>
    <field name="T3" type="real" width="10"/>
    <field name="T4" type="real" width="10"/>
    <field name="T5" type="real" width="10"/>
    <field name="T6" type="real" width="10"/>
    <field name="T7" type="real" width="10"/>
    <field name="T8" type="real" width="10"/>
  </card>
  <card name="E">
    <field name="E1" type="real" width="10"/>
    <field name="E2" type="real" width="10"/>
    <field name="E3" type="real" width="10"/>
    <field name="E4" type="real" width="10"/>
    <field name="E5" type="real" width="10"/>
    <field name="E6" type="real" width="10"/>
    <field name="E7" type="real" width="10"/>
    <field name="E8" type="real" width="10"/>
  </card>
  <card name="PR">
    <field name="PR1" type="real" width="10"/>
    <field name="PR2" type="real" width="10"/>
    <field name="PR3" type="real" width="10"/>
    <field name="PR4" type="real" width="10"/>
    <field name="PR5" type="real" width="10"/>
    <field name="PR6" type="real" width="10"/>
    <field name="PR7" type="real" width="10"/>
    <field name="PR8" type="real" width="10"/>
  </card>
  <card name="ALPHA">
    <field name="ALPHA1" type="real" width="10"/>
    <field name="ALPHA2" type="real" width="10"/>
    <field name="ALPHA3" type="real" width="10"/>
    <field name="ALPHA4" type="real" width="10"/>
    <field name="ALPHA5" type="real" width="10"/>
    <field name="ALPHA6" type="real" width="10"/>
    <field name="ALPHA7" type="real" width="10"/>
    <field name="ALPHA8" type="real" width="10"/>
  </card>
  <card name="SIGY">
    <field name="SIGY1" type="real" width="10"/>
    <field name="SIGY2" type="real" width="10"/>
    <field name="SIGY3" type="real" width="10"/>
    <field name="SIGY4" type="real" width="10"/>
    <field name="SIGY5" type="real" width="10"/>
    <field name="SIGY6" type="real" width="10"/>
    <field name="SIGY7" type="real" width="10"/>
    <field name="SIGY8" type="real" width="10"/>
  </card>
  <card name="ETAN" optional="true">
    <field name="ETAN1" type="real" width="10"/>
    <field name="ETAN2" type="real" width="10"/>
    <field name="ETAN3" type="real" width="10"/>
    <field name="ETAN4" type="real" width="10"/>
    <field name="ETAN5" type="real" width="10"/>
    <field name="ETAN6" type="real" width="10"/>
    <field name="ETAN7" type="real" width="10"/>
    <field name="ETAN8" type="real" width="10"/>
  </card>
</keyword>
