// phong.pov — isolates phong highlights: phong amount (top row) and
// phong_size (bottom row) on otherwise identical spheres.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 50 }
light_source { <-6, 8, -10> color rgb 1 }
#declare P = pigment { color rgb <0.15, 0.3, 0.7> }
sphere { <-3, 1.2, 0>, 0.95 pigment { P } finish { phong 0.2 } }
sphere { <-1, 1.2, 0>, 0.95 pigment { P } finish { phong 0.5 } }
sphere { < 1, 1.2, 0>, 0.95 pigment { P } finish { phong 0.8 } }
sphere { < 3, 1.2, 0>, 0.95 pigment { P } finish { phong 1.0 } }
sphere { <-3, -1.2, 0>, 0.95 pigment { P } finish { phong 0.9 phong_size 3 } }
sphere { <-1, -1.2, 0>, 0.95 pigment { P } finish { phong 0.9 phong_size 15 } }
sphere { < 1, -1.2, 0>, 0.95 pigment { P } finish { phong 0.9 phong_size 60 } }
sphere { < 3, -1.2, 0>, 0.95 pigment { P } finish { phong 0.9 phong_size 250 } }
