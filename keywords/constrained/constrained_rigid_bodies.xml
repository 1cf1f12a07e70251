<keyword name="*CONSTRAINED_RIGID_BODIES" support="simulated">
  <doc>Merges rigid part PIDC (constrained) into rigid part PIDL (lead).</doc>
  <repeat name="pairs">
    <card name="1">
      <field name="PIDL" type="int" width="10" required="true"/>
      <field name="PIDC" type="int" width="10" required="true"/>
      <field name="IFLAG" type="int" width="10" default="0" allowed="0 1" doc="the merged body's mass properties always come from all its parts (every value gives the same result)"/>
    </card>
  </repeat>
</keyword>
