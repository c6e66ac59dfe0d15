// lang test: seed()/rand() streams, compared with povray's #debug output.
#version 3.7;
#declare S1 = seed(0);
#declare S2 = seed(12345);
#declare S3 = seed(-7.6);
#declare S4 = seed(4294967295);
#for (I, 1, 300)
  #debug concat(str(rand(S1), 0, 10), " ", str(rand(S2), 0, 10), " ", str(rand(S3), 0, 10), " ",
                str(rand(S4), 0, 10), "\n")
#end
#debug concat(str(S1, 0, 0), str(S2, 0, 0), str(S3, 0, 0), "\n")
