<keyword name="*ALE_REFERENCE_SYSTEM_GROUP" support="parsed">
  <doc>Reference-system motion of an ALE part group. Only the first card is modelled; the cards that depend on PRTYPE may follow. Layout not verified.</doc>
  <card name="1">
    <field name="SID" type="int" width="10"/>
    <field name="STYPE" type="int" width="10" default="0"/>
    <field name="PRTYPE" type="int" width="10" default="0"/>
    <field name="PRID" type="int" width="10" default="0"/>
    <field name="BCTRAN" type="int" width="10" default="0"/>
    <field name="BCEXP" type="int" width="10" default="0"/>
    <field name="BCROT" type="int" width="10" default="0"/>
    <field name="ICOORD" type="int" width="10" default="0"/>
  </card>
  <card name="2" optional="true">
    <field name="XC" type="real" width="10"/>
    <field name="YC" type="real" width="10"/>
    <field name="ZC" type="real" width="10"/>
    <field name="EXPLIM" type="real" width="10"/>
    <field name="EFAC" type="real" width="10"/>
    <unused width="10"/>
    <field name="FRCPAD" type="real" width="10"/>
    <field name="IEXPND" type="int" width="10"/>
  </card>
  <card name="3" optional="true">
    <field name="R1" type="real" width="10"/>
    <field name="R2" type="real" width="10"/>
    <field name="R3" type="real" width="10"/>
    <field name="R4" type="real" width="10"/>
    <field name="R5" type="real" width="10"/>
    <field name="R6" type="real" width="10"/>
    <field name="R7" type="real" width="10"/>
    <field name="R8" type="real" width="10"/>
  </card>
</keyword>
