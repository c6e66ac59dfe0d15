// colour_map_unordered.pov — colour and pigment maps whose entry values are
// out of order, which POV-Ray accepts (woods.inc's T_Wood2 has .95 before
// .90): below the first entry the first, at or above the last the last,
// otherwise the blend towards the first entry above the value.  Four
// gradient strips: a value falling back mid-map, a last entry below an
// earlier one (single and two-colour entries), and a pigment map whose
// first entry lies above the second.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0.5, 0.5, -10> look_at <0.5, 0.5, 0> right 1.1*x up 0.9*y }
#declare F = finish { ambient 1 diffuse 0 };
box { <0, 0.7, 0>, <1, 0.9, 1> pigment { gradient x
  color_map { [0 rgb 0] [0.5 rgb 1] [0.3 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } finish { F } }
box { <0, 0.47, 0>, <1, 0.67, 1> pigment { gradient x
  color_map { [0 rgb 0] [0.5 rgb 1] [0.7 rgb <1, 0, 0>] [0.6 rgb <0, 0, 1>] } } finish { F } }
box { <0, 0.24, 0>, <1, 0.44, 1> pigment { gradient x
  color_map { [0 0.5 color rgb <0, 0.3, 0> color rgb 1] [0.7 0.6 color rgb <1, 0, 0> color rgb <0, 0, 1>] } }
  finish { F } }
box { <0, 0.01, 0>, <1, 0.21, 1> pigment { gradient x
  pigment_map { [0.6 rgb <0, 1, 0>] [0.2 rgb <1, 0, 1>] [0.8 rgb 1] } } finish { F } }
