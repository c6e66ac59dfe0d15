// lang test: values and built-ins, compared with povray's #debug output.
#version 3.7;
#declare A = array[2][3] {{1, 2, 3}, {4, 5, 6}};
#debug concat(str(dimensions(A), 0, 0), " ", str(dimension_size(A, 1), 0, 0), " ",
              str(dimension_size(A, 2), 0, 0), " ", str(A[1][2], 0, 0), "\n")
#declare A[0][1] = 20;
#debug concat(str(A[0][1] + A[1][0] * 2, 0, 0), "\n")
#declare B = array[3];
#declare B[0] = "zero"; #declare B[1] = "one"; #declare B[2] = concat(B[0], B[1]);
#debug concat(B[0], " ", B[1], " ", B[2], "\n")
#declare BV = array[2] {<1, 2, 3>, x};
#debug concat(vstr(3, BV[0] + BV[1], " ", 0, 0), "\n")
#ifdef (B[0]) #debug "B0 set\n" #end
#declare C = array[2];
#ifndef (C[1]) #debug "C1 unset\n" #end
#debug concat(vstr(3, <1, 2, 3>, ", ", 0, 2), "|", substr("hello", 2, 3), "|", strupr("abc"),
              strlwr("DeF"), chr(65), str(strlen("abcd"), 0, 0), str(val("3.5"), 0, 3),
              str(asc("A"), 0, 0), "\n")
#debug concat(str(3.14159, 0, -1), "|", str(3.14159, 8, 2), "|", str(-2, 0, 0), "|",
              str(1e10, 0, 3), "|", str(0.5, 5, 0), "|", str(12.5, -8, 2), "\n")
#debug concat(str(strcmp("abc", "abd"), 0, 0), " ", str(strcmp("b", "a"), 0, 0), "\n")
#debug concat(str(div(7, 2), 0, 0), str(bitwise_and(6, 3), 0, 0), str(bitwise_or(4, 1, 2), 0, 0),
              str(bitwise_xor(5, 1), 0, 0), str(select(-1, 1, 2, 3), 0, 0),
              str(select(0, 1, 2), 0, 0), str(select(1, 1, 2, 3), 0, 0), "\n")
#debug concat(str(mod(-7, 3), 0, 0), str(int(-2.5), 0, 0), str(min(3, 1, 2), 0, 0),
              str(max(3, 1, 7, 2), 0, 0), str(floor(-1.5), 0, 0), str(ceil(-1.5), 0, 0), "\n")
#declare R = vaxis_rotate(<1, 2, 3>, <1, 1, 0>, 33);
#declare R2 = vrotate(<0, 1, 0>, <90, 0, 0>);
#declare R3 = vaxis_rotate(<0, 1, 0>, x, 90);
#debug concat(vstr(3, R, ",", 0, 6), " ", vstr(3, R2, ",", 0, 6), " ", vstr(3, R3, ",", 0, 6), "\n")
#debug concat(str(tanh(1), 0, 6), str(sinh(0.5), 0, 6), str(acosh(2), 0, 6), "\n")
#debug concat(str(clock, 0, 3), " ", str(clock_delta, 0, 3), " ", str(frame_number, 0, 0), " ",
              str(version, 0, 2), " ", str(image_width, 0, 0), "\n")
#declare Q = <1, 2, 3, 4, 5>;
#debug concat(str(Q.x + Q.t, 0, 0), "\n")
#declare S = concat("a", "b", str(1, 0, 0));
#debug concat(S, " ", str(strlen(S), 0, 0), "\n")
#declare F = function(a, b) { a * b + 1 }
#declare G = function { x * x + y - z }
#declare H = function(x) { select(x, -1, 0, 1) + F(x, 2) + (x > 1) * 10 }
#debug concat(str(F(3, 4), 0, 3), " ", str(G(1, 2, 3), 0, 3), " ", str(H(2), 0, 3), " ",
              str(H(-1), 0, 3), "\n")
#declare P1 = function(x, y) { pow(x, y) + sqrt(abs(y)) + sin(x) * cos(y) + atan2(x, y) + mod(x * 10, 3) }
#for (I, 0, 5) #debug concat(str(P1(I / 3 + 0.1, I - 2.5), 0, 9), " ") #end
#debug "\n"
// Array initialisers with commas left out; clock_on without an animation.
#declare Gaps = array[4] {1, 2 3, -1}
#debug concat(str(Gaps[1], 0, 0), " ", str(Gaps[2], 0, 0), " ", str(Gaps[3], 0, 0), "\n")
#declare Grid = array[2][2] { {1 2} {3, 4} }
#debug concat(str(Grid[1][0], 0, 0), "\n")
#debug concat("clock_on ", str(clock_on, 0, 0), "\n")
