#declare I = 0;
#while (I < 3)
#end
