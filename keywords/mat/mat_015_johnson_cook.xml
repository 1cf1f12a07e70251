<keyword name="*MAT_JOHNSON_COOK" support="parsed" id_pool="material">
  <doc>Johnson-Cook plasticity and damage (used with an EOS for solids).</doc>
  <alias name="*MAT_015"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10"/>
    <field name="G" type="real" width="10"/>
    <field name="E" type="real" width="10"/>
    <field name="PR" type="real" width="10"/>
    <field name="DTF" type="real" width="10"/>
    <field name="VP" type="real" width="10" default="0.0"/>
    <field name="RATEOP" type="real" width="10" default="0.0"/>
  </card>
  <card name="2">
    <field name="A" type="real" width="10"/>
    <field name="B" type="real" width="10"/>
    <field name="N" type="real" width="10"/>
    <field name="C" type="real" width="10"/>
    <field name="M" type="real" width="10"/>
    <field name="TM" type="real" width="10"/>
    <field name="TR" type="real" width="10"/>
    <field name="EPSO" type="real" width="10"/>
  </card>
  <card name="3">
    <field name="CP" type="real" width="10"/>
    <field name="PC" type="real" width="10"/>
    <field name="SPALL" type="real" width="10" default="2.0"/>
    <field name="IT" type="real" width="10" default="0.0"/>
    <field name="D1" type="real" width="10"/>
    <field name="D2" type="real" width="10"/>
    <field name="D3" type="real" width="10"/>
    <field name="D4" type="real" width="10"/>
  </card>
  <card name="4" optional="true">
    <field name="D5" type="real" width="10"/>
    <field name="C2/P/XNP/D" type="real" width="10"/>
    <field name="EROD" type="real" width="10" default="0.0"/>
    <field name="EFMIN" type="real" width="10" default="1.0e-6"/>
    <field name="NUMINT" type="real" width="10"/>
    <field name="K" type="real" width="10"/>
    <field name="EPS1" type="real" width="10"/>
  </card>
</keyword>
