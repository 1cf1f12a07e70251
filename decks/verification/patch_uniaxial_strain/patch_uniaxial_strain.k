$ pontoon deck: patch_uniaxial_strain.k - one hexahedron stretched in x, lateral faces fixed
$ run:      pontoon run patch_uniaxial_strain.k   (< 1 s)
$ verifies: tests/verification (Patch): s_xx = (lambda + 2G) ln(L), s_yy = lambda ln(L)
*KEYWORD
*TITLE
single element uniaxial strain
*CONTROL_TERMINATION
      0.06
*DATABASE_GLSTAT
    0.0006
*DATABASE_ELOUT
    0.0006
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
element
         1         1         1
*SECTION_SOLID
         1         1
*MAT_ELASTIC
         1      7800     2e+11       0.3
*ELEMENT_SOLID
       1       1       1       2       4       3       5       6       8       7
*SET_NODE_LIST
         1
         1         3         5         7
*SET_NODE_LIST
         2
         2         4         6         8
*BOUNDARY_SPC_SET
         1         0         1         1         1         0         0         0
         2         0         0         1         1         0         0         0
*DEFINE_CURVE
         1         0         1         1         0         0
  0.000000000000e+00  2.000000000000e-01
  1.000000000000e+03  2.000000000000e-01
*BOUNDARY_PRESCRIBED_MOTION_SET
         2         1         0         1         1
*END
