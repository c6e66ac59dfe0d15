// lang test: directives, compared with povray's #debug output.
#version 3.7;
#declare V = 2;
#switch (V)
  #case (1) #debug "c1\n"
  #case (2) #debug "c2\n"
  #case (3) #debug "c3\n"
  #range (1, 5) #debug "r15\n"
  #break
  #case (2) #debug "c2b\n"
  #else #debug "else\n"
#end
#switch (7)
  #case (1) #debug "c1\n"
  #else #debug "else7\n"
  #case (7) #debug "c7 after else\n"
#end
#switch (4.5) #range (4, 5) #debug "range\n" #break #else #debug "no\n" #end
#declare I = 0;
#while (I < 10)
  #if (I = 3) #break #end
  #declare I = I + 1;
#end
#debug concat("I=", str(I, 0, 0), "\n")
#for (J, 1, 2.5, 0.5) #debug str(J, 0, 2) #end
#debug "\n"
#for (J, 3, 1, -1) #debug str(J, 0, 2) #end
#debug concat("\nJ after=", str(J, 0, 2), "\n")
#for (K, 3, 1) #debug str(K, 0, 2) #end
#declare N = 0;
#while (N < 3)
  #declare M = 0;
  #while (M < 2)
    #debug concat("(", str(N, 0, 0), ",", str(M, 0, 0), ")")
    #declare M = M + 1;
  #end
  #declare N = N + 1;
#end
#debug "\n"
#macro Inc(X) #declare X = X + 1; #end
#declare Q = 5; Inc(Q) #debug concat(str(Q, 0, 0), "\n")
#macro IncL(X) #local X = X + 1; #end
#declare Q = 5; IncL(Q) #debug concat(str(Q, 0, 0), "\n")
#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end
#debug concat(str(Fact(10), 0, 0), "\n")
#macro Rec(N) #debug concat("in ", str(N, 0, 0), "\n") #if (N > 0) Rec(N - 1) #end #debug concat("out ", str(N, 0, 0), "\n") #end
Rec(2)
#macro Loc() #local T = 7; T * 2 #end
#declare T = 1;
#debug concat(str(Loc(), 0, 0), " ", str(T, 0, 0), "\n")
#macro Vec(A, B) <A, B, A + B> #end
#declare W = Vec(1, 2) * 2;
#debug concat(vstr(3, W, ",", 0, 1), "\n")
#ifdef (W) #debug "W defined\n" #end
#undef W
#ifndef (W) #debug "W undefined\n" #end
#if (0) #debug "no\n" #elseif (1) #debug "elseif\n" #else #debug "no\n" #end
#if (defined(Q) & !defined(ZZ)) #debug "defined()\n" #end
#macro S(A) concat("<", A, ">") #end
#debug concat(S("x"), S(S("y")), "\n")
// A macro called right after #else, or right after the #end of a
// #switch that matched nothing, runs outside that block.
#macro Say(S) #if (1) #debug S #end #end
#if (0) #debug "no\n" #else Say("else-macro\n") #end
#switch (9) #case (1) #debug "no\n" #end Say("after-switch\n")
// A macro called right after a #declare of a string or a block value,
// with no ';' between them: the name is bound before the macro runs.
#macro Show(A) #debug concat("[", A, "]\n") #end
#declare Empty = ""
Show(Empty)
#declare Word = "word"
Show(Word)
#macro Kind(O) #local Copy = object { O scale 2 } #debug "object passed\n" #end
#declare Ball = sphere { <0, 0, 0>, 2 }
Kind(Ball)
#declare Glow = pigment { rgb 1 }
#macro Pig(P) #debug "pigment passed\n" #end
Pig(Glow)
#declare Joined = concat("a", S("b"))
Show(Joined)
#declare Names = array[2] { "p", "q" }
Show(Names[1])
#macro Two() 2 #end
#declare Pair = <1 Two()>;
#debug concat(vstr(2, Pair, ",", 0, 0), "\n")
#declare Sum = 1 + Two();
#debug concat(str(Sum, 0, 0), "\n")
