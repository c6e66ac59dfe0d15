// A comparison outside parentheses ends the expression (POV-Ray 3.7 fails too:
// "All #declares of float, vector, and color require semi-colon").
#version 3.7;
#declare A = 1 < 2;
