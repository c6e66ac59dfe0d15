#declare I = 1;
#end
