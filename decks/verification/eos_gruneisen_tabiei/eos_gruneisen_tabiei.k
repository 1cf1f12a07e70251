$ pontoon deck: eos_gruneisen_tabiei.k - thesis Table 4-1 / Figure 4.2 single-element EOS check
$ run:      pontoon run eos_gruneisen_tabiei.k            (~5000 cycles, < 10 s)
$ verifies: tests/verification (EosStudy): p(mu) vs the EOS with E integrated along the path
*KEYWORD
*TITLE
thesis EOS study: one water hexahedron in uniaxial strain, eos_gruneisen_tabiei
*CONTROL_TERMINATION
         4
*CONTROL_TIMESTEP
         0       0.9
*DATABASE_BINARY_D3PLOT
       0.2
*DATABASE_GLSTAT
      0.02
*DATABASE_ELOUT
      0.02
*DATABASE_HISTORY_SOLID
         1
*NODE
       1 0.000000000e+00 0.000000000e+00 0.000000000e+00       0       0
       2 1.000000000e+00 0.000000000e+00 0.000000000e+00       0       0
       3 0.000000000e+00 1.000000000e+00 0.000000000e+00       0       0
       4 1.000000000e+00 1.000000000e+00 0.000000000e+00       0       0
       5 0.000000000e+00 0.000000000e+00 1.000000000e+00       0       0
       6 1.000000000e+00 0.000000000e+00 1.000000000e+00       0       0
       7 0.000000000e+00 1.000000000e+00 1.000000000e+00       0       0
       8 1.000000000e+00 1.000000000e+00 1.000000000e+00       0       0
*PART
water
         1         1         1         1
*SECTION_SOLID
         1         1
*MAT_NULL
         1      1000    -1e+20         0
*EOS_GRUNEISEN
         1      1647      1.92    -0.096         0      0.35         1         1
         1
*ELEMENT_SOLID
       1       1       1       2       4       3       5       6       8       7
*SET_NODE_LIST
         1
         1         2         3         4
*SET_NODE_LIST
         2
         5         6         7         8
*BOUNDARY_SPC_SET
         1         0         1         1         1         0         0         0
         2         0         1         1         0         0         0         0
*DEFINE_CURVE
         1         0         1         1         0         0
  0.000000000000e+00  5.000000000000e-02
  1.000000000000e+03  5.000000000000e-02
*BOUNDARY_PRESCRIBED_MOTION_SET
         2         3         0         1        -1
*END
