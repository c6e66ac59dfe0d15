#macro One(A) A #end
#declare B = One(1, 2);
