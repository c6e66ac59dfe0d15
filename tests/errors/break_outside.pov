#declare I = 1;
#break
