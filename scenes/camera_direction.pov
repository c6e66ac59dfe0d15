// camera_direction.pov — isolates a camera given by direction/up/right
// vectors instead of angle: a long direction (narrow view), an up vector
// longer than 1 and a right vector of the image aspect, no look_at.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  location <0.5, 1.5, -9>
  direction <0, -0.08, 2.2>
  up <0, 1.2, 0>
  right <1.6, 0, 0>
}
light_source { <-5, 8, -8> color rgb 1 }
plane { y, 0 pigment { checker color rgb <0.8, 0.8, 0.8>, color rgb <0.3, 0.3, 0.35> } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.4, 0.1> } finish { phong 0.6 } }
box { <1.4, 0, -1>, <2.4, 1.8, 0> pigment { color rgb <0.2, 0.5, 0.9> } }
