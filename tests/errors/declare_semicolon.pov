// Under #version 3.5 and later a float #declare needs its semicolon (POV-Ray
// 3.7 fails the same way; 3.1 rules allow it: see rasmol_pept_bs).
#version 3.7;
#declare T = 0
sphere { 0, 1 }
