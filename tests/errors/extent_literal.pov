#version 3.7;
#declare V = max_extent(<1, 2, 3>);
