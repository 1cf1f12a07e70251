*KEYWORD
*CONTROL_TERMINATION
    1.0e-3
*SECTION_SOLID
         1
*MAT_ELASTIC
         1    7800.0   2.0e+11       0.3
*PART
block
         1         1         9
*NODE
       1             0.0             0.0             0.0
*ELEMENT_SOLID
       1       1       1      77       1       1       1       1       1       1
*END
