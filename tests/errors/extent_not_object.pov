#version 3.7;
#declare F = 2;
#declare V = min_extent(F);
