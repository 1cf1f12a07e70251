<keyword name="*MAT_USER_DEFINED_MATERIAL_MODELS" support="parsed" id_pool="material">
  <doc>User material: MT selects the routine, LMC is the number of material constants, read eight per line after the fixed cards. IORTHO=1 adds two orientation cards.</doc>
  <alias name="*MAT_041-050"/>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="RO" type="real" width="10"/>
    <field name="MT" type="int" width="10"/>
    <field name="LMC" type="int" width="10"/>
    <field name="NHV" type="int" width="10"/>
    <field name="IORTHO" type="int" width="10" default="0"/>
    <field name="IBULK" type="int" width="10"/>
    <field name="IG" type="int" width="10"/>
  </card>
  <card name="2">
    <field name="IVECT" type="int" width="10" default="0"/>
    <field name="IFAIL" type="int" width="10" default="0"/>
    <field name="ITHERM" type="int" width="10" default="0"/>
    <field name="IHYPER" type="int" width="10" default="0"/>
    <field name="IEOS" type="int" width="10" default="0"/>
    <field name="LMCA" type="int" width="10" default="0"/>
  </card>
  <card name="ortho1" when="IORTHO == 1">
    <field name="AOPT" type="real" width="10"/>
    <field name="MACF" type="real" width="10"/>
    <field name="XP" type="real" width="10"/>
    <field name="YP" type="real" width="10"/>
    <field name="ZP" type="real" width="10"/>
    <field name="A1" type="real" width="10"/>
    <field name="A2" type="real" width="10"/>
    <field name="A3" type="real" width="10"/>
  </card>
  <card name="ortho2" when="IORTHO == 1">
    <field name="V1" type="real" width="10"/>
    <field name="V2" type="real" width="10"/>
    <field name="V3" type="real" width="10"/>
    <field name="D1" type="real" width="10"/>
    <field name="D2" type="real" width="10"/>
    <field name="D3" type="real" width="10"/>
    <field name="BETA" type="real" width="10"/>
    <field name="IEVTS" type="real" width="10"/>
  </card>
  <repeat name="constants">
    <card name="constants">
      <field name="P1" type="real" width="10"/>
      <field name="P2" type="real" width="10"/>
      <field name="P3" type="real" width="10"/>
      <field name="P4" type="real" width="10"/>
      <field name="P5" type="real" width="10"/>
      <field name="P6" type="real" width="10"/>
      <field name="P7" type="real" width="10"/>
      <field name="P8" type="real" width="10"/>
    </card>
  </repeat>
</keyword>
