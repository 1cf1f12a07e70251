<keyword name="*CONTROL_ENERGY" support="parsed">
  <doc>Which energies are computed: 1 not computed, 2 computed and included in the balance.</doc>
  <card name="1">
    <field name="HGEN" type="int" width="10" default="1"/>
    <field name="RWEN" type="int" width="10" default="2"/>
    <field name="SLNTEN" type="int" width="10" default="1"/>
    <field name="RYLEN" type="int" width="10" default="1"/>
    <field name="IRGEN" type="int" width="10" default="2"/>
    <field name="MATEN" type="int" width="10" default="1"/>
    <field name="DRLEN" type="int" width="10" default="1"/>
    <field name="DISEN" type="int" width="10" default="1"/>
  </card>
</keyword>
