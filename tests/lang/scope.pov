// lang test: #declare of a name that exists assigns its most local version
// (POV-Ray's documented rule; Jmol's translucentFinish macro relies on it).
#version 3.7;
#macro TF(T)
 #local shineFactor = T;
 #if (T <= 0.25)
  #declare shineFactor = (1.0 - 4 * T);
 #end
 #debug concat("in macro ", str(shineFactor, 0, 3), "\n")
#end
TF(0)
TF(0.5)
#ifndef (shineFactor) #debug "no global shineFactor\n" #end
#declare G = 1;
#macro SetG(V) #declare G = V; #end
SetG(5)
#debug concat("global G ", str(G, 0, 0), "\n")
#macro Shadow(V)
 #local G = 10;
 #declare G = V;
 #debug concat("local G ", str(G, 0, 0), "\n")
#end
Shadow(7)
#debug concat("global G after ", str(G, 0, 0), "\n")
#macro NewGlobal() #declare Fresh = 3; #end
NewGlobal()
#debug concat("Fresh ", str(Fresh, 0, 0), "\n")
#macro Param(P) #declare P = P + 1; #debug concat("param ", str(P, 0, 0), "\n") #end
Param(4)
#declare Q = 1;
Param(Q)
#debug concat("Q ", str(Q, 0, 0), "\n")
