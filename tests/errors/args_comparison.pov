// Argument lists follow top-level rules: the < starts a vector (POV-Ray 3.7:
// "Expected ')', < found instead").
#version 3.7;
#declare A = max(1 < 2, 0);
