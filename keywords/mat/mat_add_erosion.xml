<keyword name="*MAT_ADD_EROSION" support="parsed" id_pool="material">
  <doc>Adds erosion (failure) criteria to the material with the same MID. Only the first two cards are modelled; later cards are optional.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="MID" type="int" width="10" required="true"/>
    <field name="EXCL" type="real" width="10"/>
    <field name="MXPRES" type="real" width="10"/>
    <field name="MNEPS" type="real" width="10"/>
    <field name="EFFEPS" type="real" width="10"/>
    <field name="VOLEPS" type="real" width="10"/>
    <field name="NUMFIP" type="real" width="10" default="1.0"/>
    <field name="NCS" type="real" width="10" default="1.0"/>
  </card>
  <card name="2" optional="true">
    <field name="MNPRES" type="real" width="10"/>
    <field name="SIGP1" type="real" width="10"/>
    <field name="SIGVM" type="real" width="10"/>
    <field name="MXEPS" type="real" width="10"/>
    <field name="EPSSH" type="real" width="10"/>
    <field name="SIGTH" type="real" width="10"/>
    <field name="IMPULSE" type="real" width="10"/>
    <field name="FAILTM" type="real" width="10"/>
  </card>
  <card name="3" optional="true">
    <field name="IDAM" type="int" width="10" default="0"/>
    <field name="DMGTYP" type="real" width="10"/>
    <field name="LCSDG" type="int" width="10"/>
    <field name="ECRIT" type="real" width="10"/>
    <field name="DMGEXP" type="real" width="10"/>
    <field name="DCRIT" type="real" width="10"/>
    <field name="FADEXP" type="real" width="10"/>
    <field name="LCREGD" type="int" width="10"/>
  </card>
  <card name="4" optional="true">
    <field name="SIZFLG" type="int" width="10"/>
    <field name="REFSZ" type="real" width="10"/>
    <field name="NAHSV" type="int" width="10"/>
    <field name="LCSRS" type="int" width="10"/>
    <field name="SHRF" type="real" width="10"/>
    <field name="BIAXF" type="real" width="10"/>
    <field name="LCDLIM" type="int" width="10"/>
    <field name="MIDFAIL" type="int" width="10"/>
  </card>
</keyword>
