$ pontoon deck: patch_simple_shear.k - one hexahedron in simple shear (gamma up to 0.45)
$ run:      pontoon run patch_simple_shear.k   (< 2 s)
$ verifies: tests/verification (Patch): Jaumann closed form s_xy = G sin(g), s_xx = G (1 - cos g)
*KEYWORD
*TITLE
single element simple shear
*CONTROL_TERMINATION
      0.75
*DATABASE_GLSTAT
    0.0075
*DATABASE_ELOUT
    0.0075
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
         1         2         5         6
*SET_NODE_LIST
         2
         3         4         7         8
*BOUNDARY_SPC_SET
         1         0         1         1         1         0         0         0
         2         0         0         1         1         0         0         0
*DEFINE_CURVE
         1         0         1         1         0         0
  0.000000000000e+00  6.000000000000e-01
  1.000000000000e+03  6.000000000000e-01
*BOUNDARY_PRESCRIBED_MOTION_SET
         2         1         0         1         1
*END
