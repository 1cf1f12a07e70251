<keyword name="*DATABASE_FREQUENCY_BINARY_D3PSD" support="parsed">
  <doc>Frequency-domain binary database d3psd. Card 2 (frequency range) may be omitted.</doc>
  <card name="1">
    <field name="BINARY" type="int" width="10" default="0"/>
  </card>
  <card name="2" optional="true">
    <field name="FMIN" type="real" width="10"/>
    <field name="FMAX" type="real" width="10"/>
    <field name="NFREQ" type="int" width="10"/>
    <field name="FSPACE" type="int" width="10" default="0"/>
    <field name="LCFREQ" type="int" width="10"/>
  </card>
</keyword>
