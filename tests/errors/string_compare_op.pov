// A string inside parentheses must be compared with another string (POV-Ray
// 3.7: "Expected 'string comparison operator', + found instead").
#version 3.7;
#declare S = "ab";
#if (S + 1) #end
