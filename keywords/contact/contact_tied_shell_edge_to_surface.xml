<keyword name="*CONTACT_TIED_SHELL_EDGE_TO_SURFACE" support="simulated" id_pool="contact">
  <doc>Constraint tie of the shell-edge nodes of side A (node set, part, part set, segment set) to the segments of side B, as *CONTACT_TIED_NODES_TO_SURFACE, with the rotations of the edge nodes tied to the segment's nodal rotations too (shell and beam segments; onto solids translations only), so the tie transmits forces and moments. docs/contact.md, "Tied contacts". Cards: optional ID/TITLE line (CID, HEADING), optional MPP line, then card 1 (surfaces A and B and their types: 0 segment set, 1 shell set, 2 part set, 3 part, 4 node set, 5 all), card 2, card 3, then optional cards A-G (no field of cards 2, 3 but SAST, or A-G is simulated). The second MPP line is read when the line after the first starts with '&amp;' in column 1.</doc>
  <option name="ID" order="1">
    <card name="id">
      <field name="CID" type="int" width="10"/>
      <field name="HEADING" type="string" width="70"/>
    </card>
  </option>
  <option name="TITLE" order="1">
    <card name="id">
      <field name="CID" type="int" width="10"/>
      <field name="HEADING" type="string" width="70"/>
    </card>
  </option>
  <option name="MPP" order="2">
    <card name="mpp1">
      <field name="IGNORE" type="int" width="10" default="0" support="ignored" doc="initial penetrations are not ignored"/>
      <field name="BCKT" type="int" width="10" default="200" doc="MPP search setting: the shared-memory search finds every contact, so every value gives the same result"/>
      <field name="LCBCKT" type="int" width="10" doc="MPP search setting: the shared-memory search finds every contact, so every value gives the same result"/>
      <field name="NS2TRK" type="int" width="10" default="3" doc="MPP search setting: the shared-memory search finds every contact, so every value gives the same result"/>
      <field name="INITITR" type="int" width="10" default="2" doc="MPP search setting: the shared-memory search finds every contact, so every value gives the same result"/>
      <field name="PARMAX" type="real" width="10" default="1.0005" doc="MPP search setting: the shared-memory search finds every contact, so every value gives the same result"/>
      <unused width="10"/>
      <field name="CPARM8" type="int" width="10" default="0" support="ignored"/>
    </card>
    <card name="mpp2" when="NEXT_LINE_STARTS_WITH('&amp;')">
      <unused width="1"/>
      <field name="CHKSEGS" type="int" width="9" default="0" doc="MPP search setting: the shared-memory search finds every contact, so every value gives the same result"/>
      <field name="PENSF" type="real" width="10" default="1.0" support="ignored"/>
      <field name="GRPABLE" type="int" width="10" default="0" doc="MPP search setting: the shared-memory search finds every contact, so every value gives the same result"/>
    </card>
  </option>
  <option name="OFFSET" support="ignored"/>
  <option name="BEAM_OFFSET" support="ignored"/>
  <option name="CONSTRAINED_OFFSET"/>
  <card name="1">
    <field name="SURFA" type="int" width="10" default="0"/>
    <field name="SURFB" type="int" width="10" default="0"/>
    <field name="SURFATYP" type="int" width="10" default="0"/>
    <field name="SURFBTYP" type="int" width="10" default="0"/>
    <field name="SABOXID" type="int" width="10" default="0" support="ignored"/>
    <field name="SBBOXID" type="int" width="10" default="0" support="ignored"/>
    <field name="SAPR" type="int" width="10" default="0" allowed="0 1 2" support="ignored"/>
    <field name="SBPR" type="int" width="10" default="0" allowed="0 1 2" support="ignored"/>
  </card>
  <card name="2">
    <field name="FS" type="real" width="10" default="0.0" support="ignored"/>
    <field name="FD" type="real" width="10" default="0.0" support="ignored"/>
    <field name="DC" type="real" width="10" default="0.0" support="ignored"/>
    <field name="VC" type="real" width="10" default="0.0" support="ignored"/>
    <field name="VDC" type="real" width="10" default="0.0" support="ignored"/>
    <field name="PENCHK" type="int" width="10" default="0" support="ignored"/>
    <field name="BT" type="real" width="10" default="0.0" support="ignored"/>
    <field name="DT" type="real" width="10" default="1.0e20" doc="0 means 1e20" support="ignored"/>
  </card>
  <card name="3">
    <field name="SFSA" type="real" width="10" default="1.0" support="ignored"/>
    <field name="SFSB" type="real" width="10" default="1.0" support="ignored"/>
    <field name="SAST" type="real" width="10" doc="search distance of the tie (blank or 0: the default)"/>
    <field name="SBST" type="real" width="10" support="ignored"/>
    <field name="SFSAT" type="real" width="10" default="1.0" support="ignored"/>
    <field name="SFSBT" type="real" width="10" default="1.0" support="ignored"/>
    <field name="FSF" type="real" width="10" default="1.0" support="ignored"/>
    <field name="VSF" type="real" width="10" default="1.0" support="ignored"/>
  </card>
  <card name="A" optional="true">
    <field name="SOFT" type="int" width="10" default="0" support="ignored"/>
    <field name="SOFSCL" type="real" width="10" default="0.1" support="ignored"/>
    <field name="LCIDAB" type="int" width="10" default="0" support="ignored"/>
    <field name="MAXPAR" type="real" width="10" default="1.025" support="ignored"/>
    <field name="SBOPT" type="real" width="10" default="2.0" support="ignored"/>
    <field name="DEPTH" type="int" width="10" default="2" support="ignored"/>
    <field name="BSORT" type="int" width="10" support="ignored"/>
    <field name="FRCFRQ" type="int" width="10" default="1" support="ignored"/>
  </card>
  <card name="B" optional="true">
    <field name="PENMAX" type="real" width="10" default="0.0" support="ignored"/>
    <field name="THKOPT" type="int" width="10" default="0" support="ignored"/>
    <field name="SHLTHK" type="int" width="10" default="0" support="ignored"/>
    <field name="SNLOG" type="int" width="10" default="0" support="ignored"/>
    <field name="ISYM" type="int" width="10" default="0" support="ignored"/>
    <field name="I2D3D" type="int" width="10" default="0" support="ignored"/>
    <field name="SLDTHK" type="real" width="10" default="0.0" support="ignored"/>
    <field name="SLDSTF" type="real" width="10" default="0.0" support="ignored"/>
  </card>
  <card name="C" optional="true">
    <field name="IGAP" type="int" width="10" default="1" support="ignored"/>
    <field name="IGNORE" type="int" width="10" default="0" support="ignored"/>
    <field name="DPRFAC" type="real" width="10" default="0.0" support="ignored"/>
    <field name="DTSTIF" type="real" width="10" default="0.0" support="ignored"/>
    <field name="EDGEK" type="real" width="10" default="0.0" support="ignored"/>
    <unused width="10"/>
    <field name="FLANGL" type="real" width="10" default="0.0" support="ignored"/>
    <field name="CID_RCF" type="int" width="10" default="0" support="ignored"/>
  </card>
  <card name="D" optional="true">
    <field name="Q2TRI" type="int" width="10" default="0" support="ignored"/>
    <field name="DTPCHK" type="real" width="10" default="0.0" support="ignored"/>
    <field name="SFNBR" type="real" width="10" default="0.0" support="ignored"/>
    <field name="FNLSCL" type="real" width="10" default="0.0" support="ignored"/>
    <field name="DNLSCL" type="real" width="10" default="0.0" support="ignored"/>
    <field name="TCSO" type="int" width="10" default="0" support="ignored"/>
    <field name="TIEDID" type="int" width="10" default="0" support="ignored"/>
    <field name="SHLEDG" type="int" width="10" default="0" support="ignored"/>
  </card>
  <card name="E" optional="true">
    <field name="SHAREC" type="int" width="10" default="0" support="ignored"/>
    <field name="CPARM8" type="int" width="10" default="0" support="ignored"/>
    <field name="IPBACK" type="int" width="10" default="0" support="ignored"/>
    <field name="SRNDE" type="int" width="10" default="0" support="ignored"/>
    <field name="FRICSF" type="real" width="10" default="1.0" support="ignored"/>
    <field name="ICOR" type="int" width="10" default="0" support="ignored"/>
    <field name="FTORQ" type="int" width="10" default="0" support="ignored"/>
    <field name="REGION" type="int" width="10" default="0" support="ignored"/>
  </card>
  <card name="F" optional="true">
    <field name="PSTIFF" type="int" width="10" default="0" support="ignored"/>
    <field name="IGNROFF" type="int" width="10" default="0" support="ignored"/>
    <unused width="10"/>
    <field name="FSTOL" type="real" width="10" default="2.0" support="ignored"/>
    <field name="2DBINR" type="int" width="10" default="0" support="ignored"/>
    <field name="SSFTYP" type="int" width="10" default="0" support="ignored"/>
    <field name="SWTPR" type="int" width="10" default="0" support="ignored"/>
    <field name="TETFAC" type="real" width="10" default="0.0" support="ignored"/>
  </card>
  <card name="G" optional="true">
    <unused width="10"/>
    <field name="SHLOFF" type="int" width="10" default="0" support="ignored"/>
  </card>
</keyword>
