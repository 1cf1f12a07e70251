*KEYWORD
*TITLE
two SPH particles 1e15 m apart: one step crosses ~1e16 output intervals
*CONTROL_TERMINATION
1.0e-3
*SECTION_SPH
         1
*MAT_NULL
         1    1000.0     -10.0
*EOS_GRUNEISEN
        21    1482.0      1.79
*PART
water
         1         1         1        21
*NODE
       1             0.0             0.0             0.0
       2          1.0e15             0.0             0.0
*ELEMENT_SPH
       1       1          1.0e-3
       2       1          1.0e-3
*DATABASE_GLSTAT
    1.0e-4
*DATABASE_BINARY_D3PLOT
    1.0e-4
*END
