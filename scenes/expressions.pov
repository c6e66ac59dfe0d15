// expressions.pov — isolates float and vector expressions: object positions
// and colours computed with operators and functions (sin, cos, sqrt, pow,
// vnormalize, vcross, vlength, vdot) and #declare/#local of values.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare R = 2.2;
#declare Up = vnormalize(<0, 3, 0>);
#declare Side = vcross(Up, z);          // = <1,0,0>*... left-handed check
#declare N = 7;
camera { location <0, 5, -7> look_at <0, 0, 0> }
light_source { <-3, 9, -6> color rgb 1 }
plane { Up, -1 pigment { color rgb 0.6 } }
#declare A0 = 2*pi/N;
sphere { <R*cos(0*A0), 0, R*sin(0*A0)>, 0.3 + 0.05*0 pigment { color rgb <1, 0.5 + 0.5*sin(0), 0.2> } }
sphere { <R*cos(1*A0), 0, R*sin(1*A0)>, 0.3 + 0.05*1 pigment { color rgb <1, 0.5 + 0.5*sin(1), 0.2> } }
sphere { <R*cos(2*A0), 0, R*sin(2*A0)>, 0.3 + 0.05*2 pigment { color rgb <1, 0.5 + 0.5*sin(2), 0.2> } }
sphere { <R*cos(3*A0), 0, R*sin(3*A0)>, 0.3 + 0.05*3 pigment { color rgb <1, 0.5 + 0.5*sin(3), 0.2> } }
sphere { <R*cos(4*A0), 0, R*sin(4*A0)>, 0.3 + 0.05*4 pigment { color rgb <1, 0.5 + 0.5*sin(4), 0.2> } }
sphere { <R*cos(5*A0), 0, R*sin(5*A0)>, 0.3 + 0.05*5 pigment { color rgb <1, 0.5 + 0.5*sin(5), 0.2> } }
sphere { <R*cos(6*A0), 0, R*sin(6*A0)>, 0.3 + 0.05*6 pigment { color rgb <1, 0.5 + 0.5*sin(6), 0.2> } }
#declare C = <sqrt(2), pow(2, 0.5), vlength(<1, 1, 0>)> / 2;   // all 0.7071
box { -<0.5, 0.5, 0.5>, <0.5, 0.5, 0.5> pigment { color rgb C * <1, 0.5, vdot(x, Side) + 1> } translate Side*0.0 + <0, -0.5, 0> }
sphere { 0, 0.2 pigment { srgb <0.5, 0.8, 1> } translate <0, 0.2 + abs(-0.2), -1.2> }
