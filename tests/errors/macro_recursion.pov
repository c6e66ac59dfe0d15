#macro Forever(N) Forever(N + 1) #end
#declare A = Forever(0);
