#include "colors.inc"
#include "finish.inc"

global_settings {assumed_gamma 1 max_trace_level 6}
background {color White}
camera {orthographic
  right -7.18*x up 5.38*y
  direction 1.00*z
  location <0,0,50.00> look_at <0,0,0>}


light_source {<  2.00,   3.00,  40.00> color White
  area_light <0.70, 0, 0>, <0, 0.70, 0>, 3, 3
  adaptive 1 jitter}
// no fog
#declare simple = finish {phong 0.7}
#declare pale = finish {ambient 0.5 diffuse 0.85 roughness 0.001 specular 0.200 }
#declare intermediate = finish {ambient 0.3 diffuse 0.6 specular 0.1 roughness 0.04}
#declare vmd = finish {ambient 0.0 diffuse 0.65 phong 0.1 phong_size 40.0 specular 0.5 }
#declare jmol = finish {ambient 0.2 diffuse 0.6 specular 1 roughness 0.001 metallic}
#declare ase2 = finish {ambient 0.05 brilliance 3 diffuse 0.6 metallic specular 0.7 roughness 0.04 reflection 0.15}
#declare ase3 = finish {ambient 0.15 brilliance 2 diffuse 0.6 metallic specular 1.0 roughness 0.001 reflection 0.0}
#declare glass = finish {ambient 0.05 diffuse 0.3 specular 1.0 roughness 0.001}
#declare glass2 = finish {ambient 0.01 diffuse 0.3 specular 1.0 reflection 0.25 roughness 0.001}
#declare Rcell = 0.050;
#declare Rbond = 0.100;

#macro atom(LOC, R, COL, TRANS, FIN)
  sphere{LOC, R texture{pigment{color COL transmit TRANS} finish{FIN}}}
#end
#macro constrain(LOC, R, COL, TRANS FIN)
union{torus{R, Rcell rotate 45*z texture{pigment{color COL transmit TRANS} finish{FIN}}}
     torus{R, Rcell rotate -45*z texture{pigment{color COL transmit TRANS} finish{FIN}}}
     translate LOC}
#end

// no cell vertices
atom(< -0.41,   0.70,  -3.16>, 0.30, rgb <0.56, 0.56, 0.56>, 0.0, ase3) // #0
atom(<  0.93,   0.35,  -3.00>, 0.30, rgb <0.56, 0.56, 0.56>, 0.0, ase3) // #1
atom(<  1.34,  -0.35,  -1.87>, 0.30, rgb <0.56, 0.56, 0.56>, 0.0, ase3) // #2
atom(<  0.41,  -0.70,  -0.88>, 0.30, rgb <0.56, 0.56, 0.56>, 0.0, ase3) // #3
atom(< -0.93,  -0.35,  -1.04>, 0.30, rgb <0.56, 0.56, 0.56>, 0.0, ase3) // #4
atom(< -1.34,   0.35,  -2.17>, 0.30, rgb <0.56, 0.56, 0.56>, 0.0, ase3) // #5
atom(< -0.74,   1.24,  -4.04>, 0.12, rgb <1.00, 1.00, 1.00>, 0.0, ase3) // #6
atom(<  1.65,   0.62,  -3.77>, 0.12, rgb <1.00, 1.00, 1.00>, 0.0, ase3) // #7
atom(<  2.39,  -0.62,  -1.75>, 0.12, rgb <1.00, 1.00, 1.00>, 0.0, ase3) // #8
atom(<  0.74,  -1.24,   0.00>, 0.12, rgb <1.00, 1.00, 1.00>, 0.0, ase3) // #9
atom(< -1.65,  -0.62,  -0.27>, 0.12, rgb <1.00, 1.00, 1.00>, 0.0, ase3) // #10
atom(< -2.39,   0.62,  -2.29>, 0.12, rgb <1.00, 1.00, 1.00>, 0.0, ase3) // #11
cylinder {< -0.41,   0.70,  -3.16>, <  0.26,   0.52,  -3.08>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {<  0.93,   0.35,  -3.00>, <  0.26,   0.52,  -3.08>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {< -0.41,   0.70,  -3.16>, < -0.88,   0.52,  -2.67>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {< -1.34,   0.35,  -2.17>, < -0.88,   0.52,  -2.67>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {< -0.41,   0.70,  -3.16>, < -0.57,   0.97,  -3.60>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {< -0.74,   1.24,  -4.04>, < -0.57,   0.97,  -3.60>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.0} finish{ase3}}}
cylinder {<  0.93,   0.35,  -3.00>, <  1.14,   0.00,  -2.43>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {<  1.34,  -0.35,  -1.87>, <  1.14,   0.00,  -2.43>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {<  0.93,   0.35,  -3.00>, <  1.29,   0.48,  -3.38>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {<  1.65,   0.62,  -3.77>, <  1.29,   0.48,  -3.38>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.0} finish{ase3}}}
cylinder {<  1.34,  -0.35,  -1.87>, <  0.88,  -0.52,  -1.38>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {<  0.41,  -0.70,  -0.88>, <  0.88,  -0.52,  -1.38>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {<  1.34,  -0.35,  -1.87>, <  1.86,  -0.48,  -1.81>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {<  2.39,  -0.62,  -1.75>, <  1.86,  -0.48,  -1.81>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.0} finish{ase3}}}
cylinder {<  0.41,  -0.70,  -0.88>, < -0.26,  -0.52,  -0.96>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {< -0.93,  -0.35,  -1.04>, < -0.26,  -0.52,  -0.96>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {<  0.41,  -0.70,  -0.88>, <  0.57,  -0.97,  -0.44>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {<  0.74,  -1.24,   0.00>, <  0.57,  -0.97,  -0.44>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.0} finish{ase3}}}
cylinder {< -0.93,  -0.35,  -1.04>, < -1.14,   0.00,  -1.61>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {< -1.34,   0.35,  -2.17>, < -1.14,   0.00,  -1.61>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {< -0.93,  -0.35,  -1.04>, < -1.29,  -0.48,  -0.66>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {< -1.65,  -0.62,  -0.27>, < -1.29,  -0.48,  -0.66>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.0} finish{ase3}}}
cylinder {< -1.34,   0.35,  -2.17>, < -1.86,   0.48,  -2.23>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{ase3}}}
cylinder {< -2.39,   0.62,  -2.29>, < -1.86,   0.48,  -2.23>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.0} finish{ase3}}}
// no constraints
