<keyword name="*DEFINE_CURVE" support="simulated" id_pool="curve">
  <doc>Load curve: header line, then abscissa/ordinate pairs. Values used are SFA*(A+OFFA) and SFO*(O+OFFO); SFA and SFO blank or 0 mean 1.</doc>
  <option name="TITLE">
    <card name="title" fixed_width="true">
      <field name="TITLE" type="string" width="80"/>
    </card>
  </option>
  <card name="1">
    <field name="LCID" type="int" width="10" required="true"/>
    <field name="SIDR" type="int" width="10" default="0" allowed="0 1 2" simulated="0 2" doc="dynamic relaxation is not run: 0 and 2 use the curve in the transient analysis; 1 (dynamic relaxation only) is not simulated"/>
    <field name="SFA" type="real" width="10" default="1.0"/>
    <field name="SFO" type="real" width="10" default="1.0"/>
    <field name="OFFA" type="real" width="10" default="0.0"/>
    <field name="OFFO" type="real" width="10" default="0.0"/>
    <field name="DATTYP" type="int" width="10" default="0" simulated="0" doc="0 (time or general curve); the other data types are not simulated"/>
    <field name="LCINT" type="int" width="10" default="0" doc="the points are interpolated as given (no resampling), so every value gives the same result"/>
  </card>
  <repeat name="points">
    <card name="point">
      <field name="A1" type="real" width="20" default="0.0"/>
      <field name="O1" type="real" width="20" default="0.0"/>
    </card>
  </repeat>
</keyword>
