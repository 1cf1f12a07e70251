<keyword name="*INCLUDE_TRANSFORM" support="simulated">
  <doc>Include file with ID offsets (nodes, elements, parts, materials, sets, functions/curves, other defines, the rest), title prefix/suffix, unit factors and a *DEFINE_TRANSFORMATION ID.</doc>
  <card name="file" fixed_width="true">
    <field name="FILENAME" type="string" width="80" required="true"/>
  </card>
  <card name="offsets">
    <field name="IDNOFF" type="int" width="10" default="0"/>
    <field name="IDEOFF" type="int" width="10" default="0"/>
    <field name="IDPOFF" type="int" width="10" default="0"/>
    <field name="IDMOFF" type="int" width="10" default="0"/>
    <field name="IDSOFF" type="int" width="10" default="0"/>
    <field name="IDFOFF" type="int" width="10" default="0"/>
    <field name="IDDOFF" type="int" width="10" default="0"/>
  </card>
  <card name="offsets2">
    <field name="IDROFF" type="int" width="10" default="0"/>
    <unused width="10"/>
    <field name="PREFIX" type="string" width="10"/>
    <field name="SUFFIX" type="string" width="10"/>
  </card>
  <card name="scale">
    <field name="FCTMAS" type="real" width="10" default="1.0" doc="0 means 1.0"/>
    <field name="FCTTIM" type="real" width="10" default="1.0" doc="0 means 1.0"/>
    <field name="FCTLEN" type="real" width="10" default="1.0" doc="0 means 1.0"/>
    <field name="FCTTEM" type="string" width="10" doc="temperature conversion, e.g. FtoK"/>
    <field name="INCOUT1" type="int" width="10" default="0" allowed="0 1"/>
    <field name="FCTCHG" type="real" width="10"/>
  </card>
  <card name="transform" optional="true">
    <field name="TRANID" type="int" width="10" default="0"/>
  </card>
</keyword>
