<keyword name="*RIGIDWALL_GEOMETRIC_CYLINDER" support="parsed">
  <doc>Cylindrical rigid walls (axis from tail to head, radius, length), several per keyword. MOTION adds a prescribed-motion line, DISPLAY a line with display properties.</doc>
  <option name="ID">
    <card name="id">
      <field name="RWID" type="int" width="10"/>
      <field name="HEADING" type="string" width="70"/>
    </card>
  </option>
  <option name="MOTION"/>
  <option name="DISPLAY"/>
  <repeat name="walls">
    <card name="1">
      <field name="NSID" type="int" width="10" default="0"/>
      <field name="NSIDEX" type="int" width="10" default="0"/>
      <field name="BOXID" type="int" width="10" default="0"/>
      <field name="BIRTH" type="real" width="10" default="0.0"/>
      <field name="DEATH" type="real" width="10" default="1.0e20"/>
    </card>
    <card name="2">
      <field name="XT" type="real" width="10" default="0.0"/>
      <field name="YT" type="real" width="10" default="0.0"/>
      <field name="ZT" type="real" width="10" default="0.0"/>
      <field name="XH" type="real" width="10" default="0.0"/>
      <field name="YH" type="real" width="10" default="0.0"/>
      <field name="ZH" type="real" width="10" default="0.0"/>
      <field name="FRIC" type="real" width="10" default="0.0"/>
    </card>
    <card name="3">
      <field name="RADCYL" type="real" width="10"/>
      <field name="LENCYL" type="real" width="10"/>
      <field name="NSEGS" type="int" width="10" default="0"/>
    </card>
    <card name="motion" when="OPTION(MOTION)">
      <field name="LCID" type="int" width="10"/>
      <field name="OPT" type="int" width="10" default="0"/>
      <field name="VX" type="real" width="10" default="0.0"/>
      <field name="VY" type="real" width="10" default="0.0"/>
      <field name="VZ" type="real" width="10" default="0.0"/>
    </card>
    <card name="display" when="OPTION(DISPLAY)">
      <field name="PID" type="int" width="10"/>
      <field name="RO" type="real" width="10"/>
      <field name="E" type="real" width="10"/>
      <field name="PR" type="real" width="10"/>
    </card>
  </repeat>
</keyword>
