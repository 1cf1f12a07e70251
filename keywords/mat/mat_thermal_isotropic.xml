<keyword name="*MAT_THERMAL_ISOTROPIC" support="parsed" id_pool="material">
  <doc>Isotropic thermal material: density, heat capacity HC and conductivity TC.</doc>
  <alias name="*MAT_T01"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="TMID" type="int" width="10" required="true"/>
    <field name="TRO" type="real" width="10"/>
    <field name="TGRLC" type="real" width="10"/>
    <field name="TGMULT" type="real" width="10"/>
    <field name="TLAT" type="real" width="10"/>
    <field name="HLAT" type="real" width="10"/>
  </card>
  <card name="2">
    <field name="HC" type="real" width="10"/>
    <field name="TC" type="real" width="10"/>
  </card>
</keyword>
