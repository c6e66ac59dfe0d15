// syntax_commas.pov — isolates POV-Ray's optional commas and its rule that
// '<' and '>' compare only inside parentheses: shapes written the way
// Open Babel, RasMol and VTK write them (no commas between a shape's
// vectors and floats, vectors without commas, `rgbf <1, 1, 1 0.5>`), a
// bare object identifier as a statement, comparisons in parentheses.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 0.5, 0> }
light_source { <5 10 -8> color rgb <1 1 1> }
background { color rgb <0.95 0.95 0.95> }
plane { y 0 pigment { color rgb <0.5 0.55 0.6> } }
cylinder { <-3 0 0> <-3 2 0> 0.4 pigment { color rgb <1 0.6 0.1> } }
cone { <-1.5 0 0> 0.5 <-1.5 1.5 0> 0 pigment { rgb <0.3 0.3 0.9> } }
sphere { <0 1 0> 0.8 pigment { color rgbf <1, 1, 1 0.5> } finish { phong 0.5 } }
box { <1 0 -0.5> <2 1 0.5> pigment { rgb <1 -1 0> + <0 0.8 0.2> } }
// <1 -1 0> is <0, 0>: 0 + <0, 0.8, 0.2> = <0, 0.8, 0.2> (green)
#declare Bar = cylinder { <0,0,0> <1,0,0> 0.15 pigment { rgb <0.9 0.2 0.2> } }
#declare Show = (1 < 2 & 3 > 2);
#if (Show)
  object { Bar scale <1.5 1 1> rotate <0 0 45> translate <2.5 0.2 0> }
#end
#declare Up = object { Bar translate <-0.5 2.4 0> }
Up
triangle { <-4 0 2> <-2 0 2> <-3 2.5 2> pigment { rgb <0.6 0.3 0.8> } }
