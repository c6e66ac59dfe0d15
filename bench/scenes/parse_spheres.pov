// bench: a #while loop placing N randomly placed and coloured spheres (rand).
#version 3.7;
#ifndef (N) #declare N = 100000; #end
global_settings { assumed_gamma 1 }
camera { location <0, 0, -30> look_at 0 }
light_source { <10, 20, -30>, rgb 1 }
#declare S = seed(42);
#declare I = 0;
#while (I < N)
  sphere { <rand(S) * 20 - 10, rand(S) * 20 - 10, rand(S) * 20 - 10>, 0.1
    pigment { rgb <rand(S), rand(S), rand(S)> } }
  #declare I = I + 1;
#end
