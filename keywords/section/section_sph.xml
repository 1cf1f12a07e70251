<keyword name="*SECTION_SPH" support="simulated" id_pool="section">
  <doc>SPH particle section: smoothing-length factors, activity window and kernel (0 cubic B-spline, 1 quintic, 2 quadratic, 3 quartic). ELLIPSE adds per-axis smoothing lengths; USER selects the user-defined variant with the same card.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <option name="USER"/>
  <option name="ELLIPSE" support="ignored"/>
  <card name="1">
    <field name="SECID" type="int" width="10" required="true"/>
    <field name="CSLH" type="real" width="10" default="1.2"/>
    <field name="HMIN" type="real" width="10" default="0.2"/>
    <field name="HMAX" type="real" width="10" default="2.0"/>
    <field name="SPHINI" type="real" width="10" default="0.0"/>
    <field name="DEATH" type="real" width="10" default="1.0e20"/>
    <field name="START" type="real" width="10" default="0.0"/>
    <field name="SPHKERN" type="int" width="10" default="0" allowed="0 1 2 3" simulated="0 1"/>
  </card>
  <card name="ellipse" when="OPTION(ELLIPSE)">
    <field name="HXCSLH" type="real" width="10"/>
    <field name="HYCSLH" type="real" width="10"/>
    <field name="HZCSLH" type="real" width="10"/>
    <field name="HXINI" type="real" width="10"/>
    <field name="HYINI" type="real" width="10"/>
    <field name="HZINI" type="real" width="10"/>
  </card>
</keyword>
