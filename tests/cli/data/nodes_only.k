*KEYWORD
*TITLE
nodes without elements: every state is written (empty d3plot blocks)
*CONTROL_TERMINATION
1.0e-3
*CONTROL_TIMESTEP
1.0e-5,0.9
*NODE
       1             0.0             0.0             0.0
       2             1.0             0.0             0.0
*DATABASE_BINARY_D3PLOT
1.0e-4
*DATABASE_GLSTAT
1.0e-4
*END
