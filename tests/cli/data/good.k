*KEYWORD
*TITLE
cli good deck: one SPH block and a rigid plate
*CONTROL_TERMINATION
$#  endtim
    1.0e-3
*SECTION_SPH
         1
*SECTION_SHELL
         2
     0.001     0.001     0.001     0.001
*MAT_NULL
         1    1000.0     -10.0
*MAT_RIGID
         2    7800.0   2.0e+11       0.3
*EOS_GRUNEISEN
        21    1482.0      1.79
*PART
water
         1         1         1        21
plate
         2         2         2
*NODE
       1             0.0             0.0             0.1
       2            0.01             0.0             0.1
      11            -1.0            -1.0             0.0
      12             1.0            -1.0             0.0
      13             1.0             1.0             0.0
      14            -1.0             1.0             0.0
*ELEMENT_SPH
       1       1          1.0e-3       2
*ELEMENT_SHELL
       1       2      11      12      13      14
*CONTACT_AUTOMATIC_NODES_TO_SURFACE
         1         2         3         3
*DATABASE_GLSTAT
    1.0e-4
*END
