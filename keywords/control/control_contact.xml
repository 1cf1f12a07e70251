<keyword name="*CONTROL_CONTACT" support="simulated">
  <doc>Global contact defaults; cards 2 to 6 may be omitted.</doc>
  <card name="1">
    <field name="SLSFAC" type="real" width="10" default="0.1"/>
    <field name="RWPNAL" type="real" width="10" support="ignored"/>
    <field name="ISLCHK" type="int" width="10" default="1" simulated="0 1" doc="the initial penetration check (2) is not made"/>
    <field name="SHLTHK" type="int" width="10" default="0" allowed="0 1 2" support="ignored"/>
    <field name="PENOPT" type="int" width="10" default="1" simulated="0 1"/>
    <field name="THKCHG" type="int" width="10" default="0" support="ignored"/>
    <field name="ORIEN" type="int" width="10" default="1" simulated="0 1"/>
    <field name="ENMASS" type="int" width="10" default="0" allowed="0 1 2" support="ignored"/>
  </card>
  <card name="2" optional="true">
    <field name="USRSTR" type="int" width="10" default="0" support="ignored"/>
    <field name="USRFRC" type="int" width="10" default="0" support="ignored"/>
    <field name="NSBCS" type="int" width="10" default="0" support="ignored"/>
    <field name="INTERM" type="int" width="10" default="0" support="ignored"/>
    <field name="XPENE" type="real" width="10" default="4.0" simulated="0"/>
    <field name="SSTHK" type="int" width="10" default="0" support="ignored"/>
    <field name="ECDT" type="int" width="10" default="0" support="ignored"/>
    <field name="TIEDPRJ" type="int" width="10" default="0" support="ignored"/>
  </card>
  <card name="3" optional="true">
    <field name="SFRIC" type="real" width="10" default="0.0" support="ignored"/>
    <field name="DFRIC" type="real" width="10" default="0.0" support="ignored"/>
    <field name="EDC" type="real" width="10" default="0.0" support="ignored"/>
    <field name="VFC" type="real" width="10" default="0.0" support="ignored"/>
    <field name="TH" type="real" width="10" default="0.0" support="ignored"/>
    <field name="TH_SF" type="real" width="10" default="0.0" support="ignored"/>
    <field name="PEN_SF" type="real" width="10" default="0.0" support="ignored"/>
    <field name="PTSCL" type="real" width="10" support="ignored"/>
  </card>
  <card name="4" optional="true">
    <field name="IGNORE" type="int" width="10" default="0" support="ignored"/>
    <field name="FRCENG" type="int" width="10" default="0" support="ignored"/>
    <field name="SKIPRWG" type="int" width="10" default="0" support="ignored"/>
    <field name="OUTSEG" type="int" width="10" default="0" support="ignored"/>
    <field name="SPOTSTP" type="int" width="10" default="0" support="ignored"/>
    <field name="SPOTDEL" type="int" width="10" default="0" support="ignored"/>
    <field name="SPOTHIN" type="real" width="10" support="ignored"/>
    <field name="DIR_TIE" type="int" width="10" default="0" support="ignored"/>
  </card>
  <card name="5" optional="true">
    <field name="ISYM" type="int" width="10" default="0" support="ignored"/>
    <field name="NSEROD" type="int" width="10" default="0" support="ignored"/>
    <field name="RWGAPS" type="int" width="10" default="1" simulated="0"/>
    <field name="RWGDTH" type="real" width="10" default="0.0" support="ignored"/>
    <field name="RWKSF" type="real" width="10" default="1.0" simulated="0"/>
    <field name="ICOV" type="int" width="10" default="0" support="ignored"/>
    <field name="SWRADF" type="real" width="10" default="0.0" support="ignored"/>
    <field name="ITHOFF" type="int" width="10" default="0" support="ignored"/>
  </card>
  <card name="6" optional="true">
    <field name="SHLEDG" type="int" width="10" default="0" support="ignored"/>
    <field name="PSTIFF" type="int" width="10" default="0" support="ignored"/>
    <field name="ITHCNT" type="int" width="10" default="0" support="ignored"/>
    <field name="TDCNOF" type="int" width="10" default="0" support="ignored"/>
    <field name="FTALL" type="int" width="10" default="0" support="ignored"/>
    <unused width="10"/>
    <field name="SHLTRW" type="real" width="10" default="0.0" support="ignored"/>
    <field name="IGACTC" type="int" width="10" default="0" support="ignored"/>
  </card>
</keyword>
