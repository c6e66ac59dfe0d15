#macro Inv(X) 1 / X #end
#macro Twice(X) 2 * Inv(X) #end
#declare A = Twice(0);
