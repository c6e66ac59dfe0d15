// camera_v31.pov — isolates the camera rule of language version 3.1
// (RasMol's files): below 3.5 the camera's items act where they stand, so
// an `up` with a negative y after look_at stays a vertical flip (under 3.5
// and later it would become a horizontal mirror).  Also a float #declare
// without its ';' (legal below 3.5).
#version 3.1;
global_settings { assumed_gamma 1.0 }
#declare R = 0.5
camera {
  orthographic
  location <0.2, -0.3, -10>
  look_at <0.2, -0.3, 0>
  up <0, -3, 0>
  right <4, 0, 0>
}
light_source { <5, 10, -20> color rgb 1 }
sphere { <0, 0.9, 0>, R pigment { color rgb <1, 0, 0> } }
sphere { <1.2, 0, 0>, R pigment { color rgb <0, 1, 0> } }
box { <-1.8, -1.2, 0>, <-0.8, -0.6, 1> pigment { color rgb <0.2, 0.3, 1> } }
