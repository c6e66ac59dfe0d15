// bench: the smallest useful scene, for start-up timing.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -3> look_at 0 }
light_source { <5, 5, -5> rgb 1 }
sphere { 0, 1 pigment { rgb <1, 0.5, 0.2> } finish { phong 0.5 } }
