// strings.pov — string comparisons inside parentheses (byte order), as
// POV-Ray 3.7 evaluates them, and strcmp.
#version 3.7;
#declare S = "xy";
#declare T = concat("x", "y");
#debug concat(str(("a" = "b"), 0, 0), str(("a" = "a"), 0, 0), str(("a" < "b"), 0, 0),
              str(("b" < "a"), 0, 0), str(("ab" != "ab"), 0, 0), str(("ab" >= "a"), 0, 0),
              str(("B" < "a"), 0, 0), str(("" < "a"), 0, 0), str(("ab" <= "ab"), 0, 0),
              str(("b" > "ab"), 0, 0), "\n")
#if (S = "xy") #debug "S equal\n" #end
#if (S = T & strlen(S) = 2) #debug "S = T\n" #end
#if (S != chr(120)) #debug "S differs from x\n" #end
#declare K = (substr("hello", 2, 3) = "ell") + 2 * (strupr(S) = "XY");
#debug concat(str(K, 0, 0), " ", str(strcmp("a", "b"), 0, 0), " ", str(strcmp(S, T), 0, 0), "\n")
