// A string compares only with a string (POV-Ray 3.7: "Expected 'string
// expression', float function 'float constant' found instead").
#version 3.7;
#declare A = ("ab" = 2);
