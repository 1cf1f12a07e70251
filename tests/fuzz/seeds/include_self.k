*KEYWORD
*PARAMETER_EXPRESSION
R a 2.0*3.0
I n int(a)+1
*INCLUDE
fuzz.k
*INCLUDE_PATH
sub
*INCLUDE
part.k
*NODE
%       1             0.0             0.0             0.0
+       2             1.0             0.0             0.0
*END
