#declare Arr = array[3] {1, 2, 3};
#macro Get(I) Arr[I] #end
#declare A = Get(3);
