<keyword name="*MAT_LAMINATED_COMPOSITE_FABRIC" support="parsed" id_pool="material">
  <doc>Composite fabric/laminate damage model with residual strength factors (SLIMxx) and layer erosion.</doc>
  <alias name="*MAT_058"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10"/>
    <field name="EA" type="real" width="10"/>
    <field name="EB" type="real" width="10"/>
    <field name="EC" type="real" width="10"/>
    <field name="PRBA" type="real" width="10"/>
    <field name="TAU1" type="real" width="10"/>
    <field name="GAMMA1" type="real" width="10"/>
  </card>
  <card name="2">
    <field name="GAB" type="real" width="10"/>
    <field name="GBC" type="real" width="10"/>
    <field name="GCA" type="real" width="10"/>
    <field name="SLIMT1" type="real" width="10"/>
    <field name="SLIMC1" type="real" width="10"/>
    <field name="SLIMT2" type="real" width="10"/>
    <field name="SLIMC2" type="real" width="10"/>
    <field name="SLIMS" type="real" width="10"/>
  </card>
  <card name="3">
    <field name="AOPT" type="real" width="10"/>
    <field name="TSIZE" type="real" width="10"/>
    <field name="ERODS" type="real" width="10"/>
    <field name="SOFT" type="real" width="10"/>
    <field name="FS" type="real" width="10"/>
    <field name="EPSF" type="real" width="10"/>
    <field name="EPSR" type="real" width="10"/>
    <field name="TSMD" type="real" width="10"/>
  </card>
  <card name="4">
    <field name="XP" type="real" width="10"/>
    <field name="YP" type="real" width="10"/>
    <field name="ZP" type="real" width="10"/>
    <field name="A1" type="real" width="10"/>
    <field name="A2" type="real" width="10"/>
    <field name="A3" type="real" width="10"/>
    <field name="PRCA" type="real" width="10"/>
    <field name="PRCB" type="real" width="10"/>
  </card>
  <card name="5">
    <field name="V1" type="real" width="10"/>
    <field name="V2" type="real" width="10"/>
    <field name="V3" type="real" width="10"/>
    <field name="D1" type="real" width="10"/>
    <field name="D2" type="real" width="10"/>
    <field name="D3" type="real" width="10"/>
    <field name="BETA" type="real" width="10"/>
    <field name="LCDFAIL" type="int" width="10"/>
  </card>
  <card name="6">
    <field name="E11C" type="real" width="10"/>
    <field name="E11T" type="real" width="10"/>
    <field name="E22C" type="real" width="10"/>
    <field name="E22T" type="real" width="10"/>
    <field name="GMS" type="real" width="10"/>
  </card>
  <card name="7">
    <field name="XC" type="real" width="10"/>
    <field name="XT" type="real" width="10"/>
    <field name="YC" type="real" width="10"/>
    <field name="YT" type="real" width="10"/>
    <field name="SC" type="real" width="10"/>
  </card>
</keyword>
