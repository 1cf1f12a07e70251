<keyword name="*CONTROL_MPP_DECOMPOSITION_DISTRIBUTE_ALE_ELEMENTS" support="parsed">
  <doc>MPP decomposition option for ALE elements. Card layout not verified (OVERLAP flag).</doc>
  <card name="1" optional="true">
    <field name="OVERLAP" type="int" width="10" default="0"/>
  </card>
</keyword>
