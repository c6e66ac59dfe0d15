// lang test: POV-Ray's optional commas and where comparisons exist (only
// inside parentheses), compared with povray's #debug output (issue 7).
#version 3.7;
#declare V1 = <0.95 0.95 0.95>;
#declare V2 = <1 -1 0>;
#declare V3 = <1, -1 0>;
#declare V4 = <1 +1 0>;
#declare V5 = <1 (2) 3>;
#declare V6 = <1 -(2) 3>;
#declare V7 = <1 2*3 4>;
#declare V8 = <1, 2 3, 4>;
#declare V9 = <1 2 3 4 5>;
#debug concat(vstr(3, V1, ",", 0, 3), " ", vstr(2, V2, ",", 0, 3), " ", vstr(3, V3, ",", 0, 3),
              " ", vstr(2, V4, ",", 0, 3), "\n")
#debug concat(vstr(3, V5, ",", 0, 3), " ", vstr(2, V6, ",", 0, 3), " ", vstr(3, V7, ",", 0, 3),
              "\n")
#debug concat(vstr(4, V8, ",", 0, 3), " ", vstr(5, V9, ",", 0, 3), "\n")
#declare C1 = rgbf <1, 0.5, 0.25 0.5>;
#debug concat(vstr(5, C1, ",", 0, 3), "\n")
#declare A = 2;
#declare V10 = <A -1 3>;
#debug concat(vstr(2, V10, ",", 0, 3), "\n")
// comparisons, & | and ?: inside parentheses
#declare F1 = (1 < 2 & 3 > 2);
#declare F2 = (1 = 1) + (1 <= 2) + (2 >= 3) + (1 != 2);
#declare F3 = (2 > 1 ? 5 : 6);
#declare F4 = (0 ? 2 : 1 < 2);
#declare F5 = -(1 < 2);
#declare F6 = <(1 < 2), (3 > 4), 0>;
#debug concat(str(F1, 0, 3), " ", str(F2, 0, 3), " ", str(F3, 0, 3), " ", str(F4, 0, 3), " ",
              str(F5, 0, 3), " ", vstr(3, F6, ",", 0, 3), "\n")
// a one-argument function's parentheses allow them; argument lists do not
#declare F7 = sin(1 < 2) + int(1 < 2) + sqrt(4 > 1) + floor(2 > 1);
#declare F8 = max((1 < 2), 0) + select((1 < 2), 5, 6);
#debug concat(str(F7, 0, 3), " ", str(F8, 0, 3), "\n")
#if (1 < 2 & 3 > 2) #debug "if ok\n" #end
#declare I = 0;
#while (I < 3) #declare I = I + 1; #end
#debug concat("I ", str(I, 0, 0), "\n")
// macro parameters and arguments without commas (ASE writes `TRANS FIN`)
#macro M(P1, P2 P3) #debug concat(str(P1, 0, 1), " ", str(P2, 0, 1), " ", str(P3, 0, 1), "\n") #end
M(1, 2, 3)
M(4 5 6)
M(7, 8 -1, 9)
// comparisons inside function bodies work without parentheses
#declare Fn = function { (x < 0) + 2 * (x > 1) + 4 * (x = 0.5 & y >= 1 | z != 0) }
#declare Gn = function(a, b) { select(a < b, 10, 20) + (a <= b) }
#debug concat("Fn ", str(Fn(-1, 0, 0), 0, 0), " ", str(Fn(2, 0, 0), 0, 0), " ",
              str(Fn(0.5, 1, 0), 0, 0), " ", str(Fn(0.7, 0, 1), 0, 0), "\n")
#debug concat("Gn ", str(Gn(1, 2), 0, 0), " ", str(Gn(2, 1), 0, 0), "\n")
// #version after declarations
#version 3.6;
#debug concat("version ", str(version, 0, 1), "\n")
// #render and #statistics: deprecated, the text goes to #debug (with a warning)
#render "render stream\n"
#statistics "statistics stream\n"
#debug "end\n"
