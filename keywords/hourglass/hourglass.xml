<keyword name="*HOURGLASS" support="simulated" id_pool="hourglass">
  <doc>Hourglass control and bulk viscosity for parts that name this HGID. IHQ blank or 0 means 1; QB/VDC and QW default to QM.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="HGID" type="int" width="10" required="true"/>
    <field name="IHQ" type="int" width="10" default="1" doc="solids ELFORM 1 take 1-5 (other values are an error); ELFORM 2 needs no hourglass control; shells ELFORM 2 and 10 take 1-6 (6: the assumed-strain stiffness of the membrane and rotation modes, exact in-plane bending of rectangles at QM = 1, docs/shells.md, Hourglass control); ELFORM 16 has no hourglass control and takes any value, 8 activating its warping stiffness (the full projection of warped elements, docs/shells.md, ELFORM 16)"/>
    <field name="QM" type="real" width="10" default="0.1"/>
    <field name="IBQ" type="int" width="10" doc="not used"/>
    <field name="Q1" type="real" width="10" default="1.5"/>
    <field name="Q2" type="real" width="10" default="0.06"/>
    <field name="QB/VDC" type="real" width="10" doc="shell bending hourglass coefficient: the rotation modes of ELFORM 2 and 10 shells (QM the membrane modes); no effect on the rigid shells, ELFORM 16 and the solids"/>
    <field name="QW" type="real" width="10" doc="shell warping hourglass coefficient: the out-of-plane (w) mode of ELFORM 2 and 10 shells; no effect on the rigid shells, ELFORM 16 and the solids"/>
  </card>
</keyword>
