// bench: macro-heavy parsing: N spheres, each built by nested macro calls
// (value macros inside expressions, an object macro, a loop macro with
// #local), plus a recursive macro evaluated once per row.
#version 3.7;
#ifndef (N) #declare N = 20000; #end
global_settings { assumed_gamma 1 }
camera { location <0, 0, -40> look_at 0 }
light_source { <10, 20, -30>, rgb 1 }
#macro Clamp01(V) min(max(V, 0), 1) #end
#macro Jitter(S, A) (<rand(S), rand(S), rand(S)> - 0.5) * A #end
#macro Tint(S) rgb <Clamp01(rand(S) * 1.2), Clamp01(rand(S)), Clamp01(rand(S) * 0.8)> #end
#macro Fib(K)
  #if (K < 2) #local R = K; #else #local R = Fib(K - 1) + Fib(K - 2); #end
  R
#end
#macro Ball(C, R, S)
  sphere { C + Jitter(S, R), R pigment { Tint(S) } }
#end
#macro Row(J, S)
  #local K = 0;
  #local Width = Fib(7); // 13 spheres a row
  #while (K < Width)
    Ball(<K - 6, mod(J, 40) - 20, J / 40>, 0.3, S)
    #local K = K + 1;
  #end
#end
#declare S = seed(7);
#declare J = 0;
#while (J < N / 13)
  Row(J, S)
  #declare J = J + 1;
#end
