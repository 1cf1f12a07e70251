<keyword name="*MAT_PLASTIC_KINEMATIC" support="simulated" id_pool="material">
  <doc>Bilinear elasto-plastic material with isotropic/kinematic hardening mix BETA (0 kinematic, 1 isotropic) and Cowper-Symonds rate scaling (SRC, SRP). FS is the failure plastic strain.</doc>
  <alias name="*MAT_003"/>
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
    <field name="ETAN" type="real" width="10"/>
    <field name="BETA" type="real" width="10" default="0.0"/>
  </card>
  <card name="2" optional="true">
    <field name="SRC" type="real" width="10"/>
    <field name="SRP" type="real" width="10"/>
    <field name="FS" type="real" width="10"/>
    <field name="VP" type="real" width="10" default="0.0" allowed="0.0 1.0"/>
  </card>
</keyword>
