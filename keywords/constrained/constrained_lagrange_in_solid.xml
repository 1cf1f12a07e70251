<keyword name="*CONSTRAINED_LAGRANGE_IN_SOLID" support="parsed">
  <doc>Couples a Lagrangian structure (SLAVE) to ALE/Eulerian material (MASTER). Only the first three cards are modelled; layout of cards 2-3 not verified.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="SLAVE" type="int" width="10"/>
    <field name="MASTER" type="int" width="10"/>
    <field name="SSTYP" type="int" width="10" default="0"/>
    <field name="MSTYP" type="int" width="10" default="0"/>
    <field name="NQUAD" type="int" width="10" default="0"/>
    <field name="CTYPE" type="int" width="10" default="2"/>
    <field name="DIREC" type="int" width="10" default="1"/>
    <field name="MCOUP" type="int" width="10" default="0"/>
  </card>
  <card name="2" optional="true">
    <field name="START" type="real" width="10" default="0.0"/>
    <field name="END" type="real" width="10" default="1.0e10"/>
    <field name="PFAC" type="real" width="10" default="0.1"/>
    <field name="FRIC" type="real" width="10" default="0.0"/>
    <field name="FRCMIN" type="real" width="10" default="0.5"/>
    <field name="NORM" type="int" width="10" default="0"/>
    <field name="NORMTYP" type="int" width="10" default="0"/>
    <field name="DAMP" type="real" width="10" default="0.0"/>
  </card>
  <card name="3" optional="true">
    <field name="CQ" type="real" width="10" default="0.0"/>
    <field name="HMIN" type="real" width="10"/>
    <field name="HMAX" type="real" width="10"/>
    <field name="ILEAK" type="int" width="10" default="0"/>
    <field name="PLEAK" type="real" width="10" default="0.1"/>
    <field name="LCIDPOR" type="int" width="10"/>
    <field name="NVENT" type="int" width="10" default="0"/>
    <field name="IBLOCK" type="int" width="10" default="0"/>
  </card>
  <card name="4" optional="true">
    <field name="IBOXID" type="int" width="10"/>
    <field name="IPENCHK" type="int" width="10" default="0"/>
    <field name="INTFORC" type="int" width="10" default="0"/>
    <field name="IALESOF" type="int" width="10" default="0"/>
    <field name="LAGMUL" type="real" width="10" default="0.0"/>
    <field name="PFACMM" type="int" width="10" default="0"/>
    <field name="THKF" type="real" width="10" default="0.0"/>
  </card>
</keyword>
