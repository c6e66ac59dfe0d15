#version 3.7;
sky_sphere { rotate y * 30 }
