#include "colors.inc"
#include "finish.inc"

global_settings {assumed_gamma 1 max_trace_level 6}
background {color rgb <0.9,0.9,1.0>}
camera {perspective
  right -24.07*x up 18.05*y
  direction 60.00*z
  location <0,0,60.00> look_at <0,0,0>}
light_source {< 20.00,  20.00,  50.00> color rgb <0.3,0.3,0.3>}

light_source {<  2.00,   3.00,  40.00> color White
  area_light <0.70, 0, 0>, <0, 0.70, 0>, 3, 3
  adaptive 1 jitter}
fog {fog_type 1 distance 100.0000 color color rgb <0.9,0.9,1.0>}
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

cylinder {<-10.17,  -8.50,  -3.80>, <  6.15,  -7.07,  -6.69>, Rcell pigment {Black}}
cylinder {< -4.78,  -3.08, -18.57>, < 11.53,  -1.66, -21.46>, Rcell pigment {Black}}
cylinder {< -5.03,   7.07, -14.94>, < 11.29,   8.50, -17.82>, Rcell pigment {Black}}
cylinder {<-10.41,   1.66,  -0.16>, <  5.90,   3.08,  -3.05>, Rcell pigment {Black}}
cylinder {<-10.17,  -8.50,  -3.80>, < -4.78,  -3.08, -18.57>, Rcell pigment {Black}}
cylinder {<  6.15,  -7.07,  -6.69>, < 11.53,  -1.66, -21.46>, Rcell pigment {Black}}
cylinder {<  5.90,   3.08,  -3.05>, < 11.29,   8.50, -17.82>, Rcell pigment {Black}}
cylinder {<-10.41,   1.66,  -0.16>, < -5.03,   7.07, -14.94>, Rcell pigment {Black}}
cylinder {<-10.17,  -8.50,  -3.80>, <-10.41,   1.66,  -0.16>, Rcell pigment {Black}}
cylinder {<  6.15,  -7.07,  -6.69>, <  5.90,   3.08,  -3.05>, Rcell pigment {Black}}
cylinder {< 11.53,  -1.66, -21.46>, < 11.29,   8.50, -17.82>, Rcell pigment {Black}}
cylinder {< -4.78,  -3.08, -18.57>, < -5.03,   7.07, -14.94>, Rcell pigment {Black}}
atom(<-10.22,  -6.62,  -3.12>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #0
atom(< -7.50,  -6.38,  -3.61>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #1
atom(< -4.78,  -6.14,  -4.09>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #2
atom(< -2.06,  -5.90,  -4.57>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #3
atom(<  0.66,  -5.67,  -5.05>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #4
atom(<  3.38,  -5.43,  -5.53>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #5
atom(< -9.32,  -5.71,  -5.59>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #6
atom(< -6.60,  -5.48,  -6.07>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #7
atom(< -3.88,  -5.24,  -6.55>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #8
atom(< -1.16,  -5.00,  -7.03>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #9
atom(<  1.56,  -4.76,  -7.51>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #10
atom(<  4.28,  -4.53,  -7.99>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #11
atom(< -8.42,  -4.81,  -8.05>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #12
atom(< -5.70,  -4.57,  -8.53>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #13
atom(< -2.98,  -4.34,  -9.01>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #14
atom(< -0.26,  -4.10,  -9.49>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #15
atom(<  2.46,  -3.86,  -9.97>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #16
atom(<  5.18,  -3.62, -10.45>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #17
atom(< -7.52,  -3.91, -10.51>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #18
atom(< -4.80,  -3.67, -10.99>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #19
atom(< -2.08,  -3.43, -11.47>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #20
atom(<  0.64,  -3.20, -11.95>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #21
atom(<  3.36,  -2.96, -12.44>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #22
atom(<  6.08,  -2.72, -12.92>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #23
atom(< -6.62,  -3.01, -12.97>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #24
atom(< -3.90,  -2.77, -13.45>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #25
atom(< -1.18,  -2.53, -13.93>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #26
atom(<  1.53,  -2.29, -14.42>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #27
atom(<  4.25,  -2.05, -14.90>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #28
atom(<  6.97,  -1.82, -15.38>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #29
atom(< -5.73,  -2.10, -15.43>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #30
atom(< -3.01,  -1.87, -15.92>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #31
atom(< -0.29,  -1.63, -16.40>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #32
atom(<  2.43,  -1.39, -16.88>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #33
atom(<  5.15,  -1.15, -17.36>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #34
atom(<  7.87,  -0.91, -17.84>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, ase2) // #35
atom(< -9.06,  -4.11,  -3.34>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #36
atom(< -6.34,  -3.87,  -3.82>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #37
atom(< -3.62,  -3.63,  -4.31>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #38
atom(< -0.90,  -3.39,  -4.79>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #39
atom(<  1.82,  -3.16,  -5.27>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #40
atom(<  4.54,  -2.92,  -5.75>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #41
atom(< -8.16,  -3.20,  -5.80>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #42
atom(< -5.44,  -2.97,  -6.29>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #43
atom(< -2.72,  -2.73,  -6.77>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #44
atom(< -0.00,  -2.49,  -7.25>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #45
atom(<  2.71,  -2.25,  -7.73>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #46
atom(<  5.43,  -2.01,  -8.21>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #47
atom(< -7.26,  -2.30,  -8.27>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #48
atom(< -4.55,  -2.06,  -8.75>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #49
atom(< -1.83,  -1.83,  -9.23>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #50
atom(<  0.89,  -1.59,  -9.71>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #51
atom(<  3.61,  -1.35, -10.19>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #52
atom(<  6.33,  -1.11, -10.67>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #53
atom(< -6.37,  -1.40, -10.73>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #54
atom(< -3.65,  -1.16, -11.21>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #55
atom(< -0.93,  -0.92, -11.69>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #56
atom(<  1.79,  -0.68, -12.17>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #57
atom(<  4.51,  -0.45, -12.65>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #58
atom(<  7.23,  -0.21, -13.14>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #59
atom(< -5.47,  -0.50, -13.19>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #60
atom(< -2.75,  -0.26, -13.67>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #61
atom(< -0.03,  -0.02, -14.15>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #62
atom(<  2.69,   0.22, -14.64>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #63
atom(<  5.41,   0.46, -15.12>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #64
atom(<  8.13,   0.69, -15.60>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #65
atom(< -4.57,   0.41, -15.65>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #66
atom(< -1.85,   0.64, -16.13>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #67
atom(<  0.87,   0.88, -16.62>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #68
atom(<  3.59,   1.12, -17.10>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #69
atom(<  6.31,   1.36, -17.58>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #70
atom(<  9.03,   1.60, -18.06>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, vmd) // #71
atom(<-10.63,  -1.83,  -3.08>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #72
atom(< -7.91,  -1.60,  -3.56>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #73
atom(< -5.19,  -1.36,  -4.04>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #74
atom(< -2.47,  -1.12,  -4.52>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #75
atom(<  0.25,  -0.88,  -5.01>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #76
atom(<  2.97,  -0.64,  -5.49>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #77
atom(< -9.73,  -0.93,  -5.54>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #78
atom(< -7.01,  -0.69,  -6.02>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #79
atom(< -4.29,  -0.46,  -6.50>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #80
atom(< -1.57,  -0.22,  -6.99>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #81
atom(<  1.15,   0.02,  -7.47>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #82
atom(<  3.87,   0.26,  -7.95>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #83
atom(< -8.83,  -0.03,  -8.00>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #84
atom(< -6.11,   0.21,  -8.49>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #85
atom(< -3.39,   0.45,  -8.97>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #86
atom(< -0.67,   0.68,  -9.45>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #87
atom(<  2.05,   0.92,  -9.93>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #88
atom(<  4.77,   1.16, -10.41>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #89
atom(< -7.93,   0.87, -10.47>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #90
atom(< -5.21,   1.11, -10.95>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #91
atom(< -2.49,   1.35, -11.43>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #92
atom(<  0.23,   1.59, -11.91>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #93
atom(<  2.95,   1.83, -12.39>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #94
atom(<  5.66,   2.06, -12.87>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #95
atom(< -7.03,   1.78, -12.93>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #96
atom(< -4.31,   2.01, -13.41>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #97
atom(< -1.60,   2.25, -13.89>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #98
atom(<  1.12,   2.49, -14.37>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #99
atom(<  3.84,   2.73, -14.85>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #100
atom(<  6.56,   2.97, -15.34>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #101
atom(< -6.14,   2.68, -15.39>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #102
atom(< -3.42,   2.92, -15.87>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #103
atom(< -0.70,   3.16, -16.35>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #104
atom(<  2.02,   3.39, -16.83>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #105
atom(<  4.74,   3.63, -17.32>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #106
atom(<  7.46,   3.87, -17.80>, 1.09, rgb <0.82, 0.82, 0.88>, 0.0, jmol) // #107
atom(<-10.37,  -0.23,  -0.84>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #108
atom(< -7.65,   0.01,  -1.32>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #109
atom(< -4.93,   0.25,  -1.80>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #110
atom(< -2.21,   0.49,  -2.28>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #111
atom(<  0.51,   0.73,  -2.76>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #112
atom(<  3.23,   0.96,  -3.24>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #113
atom(< -9.47,   0.68,  -3.30>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #114
atom(< -6.75,   0.91,  -3.78>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #115
atom(< -4.03,   1.15,  -4.26>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #116
atom(< -1.31,   1.39,  -4.74>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #117
atom(<  1.41,   1.63,  -5.22>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #118
atom(<  4.13,   1.87,  -5.71>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #119
atom(< -8.57,   1.58,  -5.76>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #120
atom(< -5.85,   1.82,  -6.24>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #121
atom(< -3.13,   2.05,  -6.72>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #122
atom(< -0.42,   2.29,  -7.21>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #123
atom(<  2.30,   2.53,  -7.69>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #124
atom(<  5.02,   2.77,  -8.17>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #125
atom(< -7.68,   2.48,  -8.22>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #126
atom(< -4.96,   2.72,  -8.70>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #127
atom(< -2.24,   2.96,  -9.19>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #128
atom(<  0.48,   3.20,  -9.67>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #129
atom(<  3.20,   3.43, -10.15>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #130
atom(<  5.92,   3.67, -10.63>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #131
atom(< -6.78,   3.38, -10.69>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #132
atom(< -4.06,   3.62, -11.17>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #133
atom(< -1.34,   3.86, -11.65>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #134
atom(<  1.38,   4.10, -12.13>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #135
atom(<  4.10,   4.34, -12.61>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #136
atom(<  6.82,   4.57, -13.09>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #137
atom(< -5.88,   4.29, -13.15>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #138
atom(< -3.16,   4.53, -13.63>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #139
atom(< -0.44,   4.76, -14.11>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #140
atom(<  2.28,   5.00, -14.59>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #141
atom(<  5.00,   5.24, -15.07>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #142
atom(<  7.72,   5.48, -15.55>, 1.09, rgb <0.82, 0.82, 0.88>, 0.4, intermediate) // #143
atom(< -9.43,   1.60,  -0.39>, 0.61, rgb <0.56, 0.56, 0.56>, 0.0, simple) // #144
atom(< -9.46,   2.68,   0.00>, 0.53, rgb <1.00, 0.05, 0.05>, 0.0, glass) // #145
atom(< -6.05,   3.13,  -4.44>, 0.61, rgb <0.56, 0.56, 0.56>, 0.0, simple) // #146
atom(< -6.07,   4.22,  -4.05>, 0.53, rgb <1.00, 0.05, 0.05>, 0.0, glass) // #147
atom(< -2.66,   4.66,  -8.49>, 0.61, rgb <0.56, 0.56, 0.56>, 0.0, simple) // #148
atom(< -2.69,   5.75,  -8.11>, 0.53, rgb <1.00, 0.05, 0.05>, 0.0, glass) // #149
atom(<  2.80,   2.67,  -2.55>, 0.61, rgb <0.56, 0.56, 0.56>, 0.0, simple) // #150
atom(<  2.77,   3.75,  -2.16>, 0.53, rgb <1.00, 0.05, 0.05>, 0.0, glass) // #151
atom(<-11.51,   5.13, -10.38>, 0.61, rgb <0.56, 0.56, 0.56>, 0.0, simple) // #152
atom(<-11.53,   6.21,  -9.99>, 0.53, rgb <1.00, 0.05, 0.05>, 0.0, glass) // #153
cylinder {<-10.22,  -6.62,  -3.12>, < -8.86,  -6.50,  -3.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -7.50,  -6.38,  -3.61>, < -8.86,  -6.50,  -3.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<-10.22,  -6.62,  -3.12>, < -9.77,  -6.17,  -4.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -9.32,  -5.71,  -5.59>, < -9.77,  -6.17,  -4.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<-10.22,  -6.62,  -3.12>, < -9.64,  -5.36,  -3.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -9.06,  -4.11,  -3.34>, < -9.64,  -5.36,  -3.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.50,  -6.38,  -3.61>, < -7.05,  -5.93,  -4.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.60,  -5.48,  -6.07>, < -7.05,  -5.93,  -4.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -7.50,  -6.38,  -3.61>, < -8.41,  -6.05,  -4.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -9.32,  -5.71,  -5.59>, < -8.41,  -6.05,  -4.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -7.50,  -6.38,  -3.61>, < -6.92,  -5.12,  -3.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.34,  -3.87,  -3.82>, < -6.92,  -5.12,  -3.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.50,  -6.38,  -3.61>, < -8.28,  -5.24,  -3.47>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -9.06,  -4.11,  -3.34>, < -8.28,  -5.24,  -3.47>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.50,  -6.38,  -3.61>, < -6.14,  -6.26,  -3.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.78,  -6.14,  -4.09>, < -6.14,  -6.26,  -3.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.78,  -6.14,  -4.09>, < -5.69,  -5.81,  -5.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.60,  -5.48,  -6.07>, < -5.69,  -5.81,  -5.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.78,  -6.14,  -4.09>, < -5.56,  -5.01,  -3.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.34,  -3.87,  -3.82>, < -5.56,  -5.01,  -3.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.78,  -6.14,  -4.09>, < -4.33,  -5.69,  -5.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.88,  -5.24,  -6.55>, < -4.33,  -5.69,  -5.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.78,  -6.14,  -4.09>, < -3.42,  -6.02,  -4.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.06,  -5.90,  -4.57>, < -3.42,  -6.02,  -4.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.78,  -6.14,  -4.09>, < -4.20,  -4.89,  -4.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.62,  -3.63,  -4.31>, < -4.20,  -4.89,  -4.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.06,  -5.90,  -4.57>, < -1.48,  -4.65,  -4.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.90,  -3.39,  -4.79>, < -1.48,  -4.65,  -4.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.06,  -5.90,  -4.57>, < -2.97,  -5.57,  -5.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.88,  -5.24,  -6.55>, < -2.97,  -5.57,  -5.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.06,  -5.90,  -4.57>, < -0.70,  -5.78,  -4.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.66,  -5.67,  -5.05>, < -0.70,  -5.78,  -4.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.06,  -5.90,  -4.57>, < -1.61,  -5.45,  -5.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.16,  -5.00,  -7.03>, < -1.61,  -5.45,  -5.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.06,  -5.90,  -4.57>, < -2.84,  -4.77,  -4.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.62,  -3.63,  -4.31>, < -2.84,  -4.77,  -4.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.66,  -5.67,  -5.05>, < -0.12,  -4.53,  -4.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.90,  -3.39,  -4.79>, < -0.12,  -4.53,  -4.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.66,  -5.67,  -5.05>, < -0.25,  -5.33,  -6.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.16,  -5.00,  -7.03>, < -0.25,  -5.33,  -6.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.66,  -5.67,  -5.05>, <  1.11,  -5.21,  -6.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.56,  -4.76,  -7.51>, <  1.11,  -5.21,  -6.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.66,  -5.67,  -5.05>, <  2.02,  -5.55,  -5.29>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.38,  -5.43,  -5.53>, <  2.02,  -5.55,  -5.29>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.66,  -5.67,  -5.05>, <  1.24,  -4.41,  -5.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.82,  -3.16,  -5.27>, <  1.24,  -4.41,  -5.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.38,  -5.43,  -5.53>, <  3.83,  -4.98,  -6.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.28,  -4.53,  -7.99>, <  3.83,  -4.98,  -6.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.38,  -5.43,  -5.53>, <  2.47,  -5.10,  -6.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.56,  -4.76,  -7.51>, <  2.47,  -5.10,  -6.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.38,  -5.43,  -5.53>, <  2.60,  -4.29,  -5.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.82,  -3.16,  -5.27>, <  2.60,  -4.29,  -5.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.38,  -5.43,  -5.53>, <  3.96,  -4.17,  -5.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.54,  -2.92,  -5.75>, <  3.96,  -4.17,  -5.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.38,  -5.43,  -5.53>, <  4.74,  -5.31,  -5.77>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<-10.22,  -6.62,  -3.12>, <-11.57,  -6.74,  -2.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -9.32,  -5.71,  -5.59>, < -7.96,  -5.60,  -5.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.60,  -5.48,  -6.07>, < -7.96,  -5.60,  -5.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -9.32,  -5.71,  -5.59>, < -8.74,  -4.46,  -5.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -8.16,  -3.20,  -5.80>, < -8.74,  -4.46,  -5.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -9.32,  -5.71,  -5.59>, < -9.19,  -4.91,  -4.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -9.06,  -4.11,  -3.34>, < -9.19,  -4.91,  -4.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -9.32,  -5.71,  -5.59>, < -8.87,  -5.26,  -6.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -8.42,  -4.81,  -8.05>, < -8.87,  -5.26,  -6.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.60,  -5.48,  -6.07>, < -6.47,  -4.67,  -4.95>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.34,  -3.87,  -3.82>, < -6.47,  -4.67,  -4.95>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.60,  -5.48,  -6.07>, < -7.38,  -4.34,  -5.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -8.16,  -3.20,  -5.80>, < -7.38,  -4.34,  -5.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.60,  -5.48,  -6.07>, < -5.24,  -5.36,  -6.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.88,  -5.24,  -6.55>, < -5.24,  -5.36,  -6.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.60,  -5.48,  -6.07>, < -6.02,  -4.22,  -6.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.44,  -2.97,  -6.29>, < -6.02,  -4.22,  -6.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.60,  -5.48,  -6.07>, < -7.51,  -5.14,  -7.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -8.42,  -4.81,  -8.05>, < -7.51,  -5.14,  -7.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.60,  -5.48,  -6.07>, < -6.15,  -5.03,  -7.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.70,  -4.57,  -8.53>, < -6.15,  -5.03,  -7.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.88,  -5.24,  -6.55>, < -2.52,  -5.12,  -6.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.16,  -5.00,  -7.03>, < -2.52,  -5.12,  -6.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.88,  -5.24,  -6.55>, < -3.30,  -3.98,  -6.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.72,  -2.73,  -6.77>, < -3.30,  -3.98,  -6.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.88,  -5.24,  -6.55>, < -4.66,  -4.10,  -6.42>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.44,  -2.97,  -6.29>, < -4.66,  -4.10,  -6.42>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.88,  -5.24,  -6.55>, < -3.75,  -4.43,  -5.43>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.62,  -3.63,  -4.31>, < -3.75,  -4.43,  -5.43>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.88,  -5.24,  -6.55>, < -4.79,  -4.91,  -7.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.70,  -4.57,  -8.53>, < -4.79,  -4.91,  -7.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.88,  -5.24,  -6.55>, < -3.43,  -4.79,  -7.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.98,  -4.34,  -9.01>, < -3.43,  -4.79,  -7.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.16,  -5.00,  -7.03>, < -1.03,  -4.20,  -5.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.90,  -3.39,  -4.79>, < -1.03,  -4.20,  -5.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.16,  -5.00,  -7.03>, < -0.58,  -3.75,  -7.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.00,  -2.49,  -7.25>, < -0.58,  -3.75,  -7.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.16,  -5.00,  -7.03>, < -1.94,  -3.86,  -6.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.72,  -2.73,  -6.77>, < -1.94,  -3.86,  -6.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.16,  -5.00,  -7.03>, < -2.07,  -4.67,  -8.02>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.98,  -4.34,  -9.01>, < -2.07,  -4.67,  -8.02>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.16,  -5.00,  -7.03>, < -0.71,  -4.55,  -8.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.26,  -4.10,  -9.49>, < -0.71,  -4.55,  -8.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.16,  -5.00,  -7.03>, <  0.20,  -4.88,  -7.27>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.56,  -4.76,  -7.51>, <  0.20,  -4.88,  -7.27>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.56,  -4.76,  -7.51>, <  0.78,  -3.63,  -7.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.00,  -2.49,  -7.25>, <  0.78,  -3.63,  -7.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.56,  -4.76,  -7.51>, <  0.65,  -4.43,  -8.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.26,  -4.10,  -9.49>, <  0.65,  -4.43,  -8.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.56,  -4.76,  -7.51>, <  2.01,  -4.31,  -8.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.46,  -3.86,  -9.97>, <  2.01,  -4.31,  -8.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.56,  -4.76,  -7.51>, <  2.92,  -4.64,  -7.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.28,  -4.53,  -7.99>, <  2.92,  -4.64,  -7.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.56,  -4.76,  -7.51>, <  1.69,  -3.96,  -6.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.82,  -3.16,  -5.27>, <  1.69,  -3.96,  -6.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.56,  -4.76,  -7.51>, <  2.14,  -3.51,  -7.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.71,  -2.25,  -7.73>, <  2.14,  -3.51,  -7.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.28,  -4.53,  -7.99>, <  3.37,  -4.19,  -8.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.46,  -3.86,  -9.97>, <  3.37,  -4.19,  -8.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.28,  -4.53,  -7.99>, <  4.73,  -4.07,  -9.22>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.18,  -3.62, -10.45>, <  4.73,  -4.07,  -9.22>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.28,  -4.53,  -7.99>, <  3.50,  -3.39,  -7.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.71,  -2.25,  -7.73>, <  3.50,  -3.39,  -7.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.28,  -4.53,  -7.99>, <  4.41,  -3.72,  -6.87>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.54,  -2.92,  -5.75>, <  4.41,  -3.72,  -6.87>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.28,  -4.53,  -7.99>, <  4.86,  -3.27,  -8.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.43,  -2.01,  -8.21>, <  4.86,  -3.27,  -8.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.28,  -4.53,  -7.99>, <  5.19,  -4.86,  -7.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<-10.22,  -6.62,  -3.12>, <-11.13,  -6.28,  -4.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.28,  -4.53,  -7.99>, <  5.64,  -4.41,  -8.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -9.32,  -5.71,  -5.59>, <-10.68,  -5.83,  -5.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -8.42,  -4.81,  -8.05>, < -8.29,  -4.01,  -6.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -8.16,  -3.20,  -5.80>, < -8.29,  -4.01,  -6.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -8.42,  -4.81,  -8.05>, < -7.97,  -4.36,  -9.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -7.52,  -3.91, -10.51>, < -7.97,  -4.36,  -9.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -8.42,  -4.81,  -8.05>, < -7.84,  -3.56,  -8.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -7.26,  -2.30,  -8.27>, < -7.84,  -3.56,  -8.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -8.42,  -4.81,  -8.05>, < -7.06,  -4.69,  -8.29>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.70,  -4.57,  -8.53>, < -7.06,  -4.69,  -8.29>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.70,  -4.57,  -8.53>, < -5.57,  -3.77,  -7.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.44,  -2.97,  -6.29>, < -5.57,  -3.77,  -7.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.70,  -4.57,  -8.53>, < -6.61,  -4.24,  -9.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -7.52,  -3.91, -10.51>, < -6.61,  -4.24,  -9.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.70,  -4.57,  -8.53>, < -6.48,  -3.44,  -8.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -7.26,  -2.30,  -8.27>, < -6.48,  -3.44,  -8.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.70,  -4.57,  -8.53>, < -5.12,  -3.32,  -8.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.55,  -2.06,  -8.75>, < -5.12,  -3.32,  -8.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.70,  -4.57,  -8.53>, < -5.25,  -4.12,  -9.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.80,  -3.67, -10.99>, < -5.25,  -4.12,  -9.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.70,  -4.57,  -8.53>, < -4.34,  -4.46,  -8.77>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.98,  -4.34,  -9.01>, < -4.34,  -4.46,  -8.77>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.98,  -4.34,  -9.01>, < -2.85,  -3.53,  -7.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.72,  -2.73,  -6.77>, < -2.85,  -3.53,  -7.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.98,  -4.34,  -9.01>, < -3.76,  -3.20,  -8.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.55,  -2.06,  -8.75>, < -3.76,  -3.20,  -8.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.98,  -4.34,  -9.01>, < -3.89,  -4.00, -10.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.80,  -3.67, -10.99>, < -3.89,  -4.00, -10.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.98,  -4.34,  -9.01>, < -2.40,  -3.08,  -9.12>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.83,  -1.83,  -9.23>, < -2.40,  -3.08,  -9.12>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.98,  -4.34,  -9.01>, < -2.53,  -3.88, -10.24>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.08,  -3.43, -11.47>, < -2.53,  -3.88, -10.24>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.98,  -4.34,  -9.01>, < -1.62,  -4.22,  -9.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.26,  -4.10,  -9.49>, < -1.62,  -4.22,  -9.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.26,  -4.10,  -9.49>, < -0.13,  -3.29,  -8.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.00,  -2.49,  -7.25>, < -0.13,  -3.29,  -8.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.26,  -4.10,  -9.49>, < -1.04,  -2.96,  -9.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.83,  -1.83,  -9.23>, < -1.04,  -2.96,  -9.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.26,  -4.10,  -9.49>, < -1.17,  -3.77, -10.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.08,  -3.43, -11.47>, < -1.17,  -3.77, -10.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.26,  -4.10,  -9.49>, <  1.10,  -3.98,  -9.73>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.46,  -3.86,  -9.97>, <  1.10,  -3.98,  -9.73>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.26,  -4.10,  -9.49>, <  0.19,  -3.65, -10.72>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.64,  -3.20, -11.95>, <  0.19,  -3.65, -10.72>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.26,  -4.10,  -9.49>, <  0.32,  -2.84,  -9.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.89,  -1.59,  -9.71>, <  0.32,  -2.84,  -9.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.46,  -3.86,  -9.97>, <  2.91,  -3.41, -11.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.36,  -2.96, -12.44>, <  2.91,  -3.41, -11.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.46,  -3.86,  -9.97>, <  3.82,  -3.74, -10.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.18,  -3.62, -10.45>, <  3.82,  -3.74, -10.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.46,  -3.86,  -9.97>, <  1.55,  -3.53, -10.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.64,  -3.20, -11.95>, <  1.55,  -3.53, -10.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.46,  -3.86,  -9.97>, <  1.68,  -2.72,  -9.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.89,  -1.59,  -9.71>, <  1.68,  -2.72,  -9.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.46,  -3.86,  -9.97>, <  2.59,  -3.06,  -8.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.71,  -2.25,  -7.73>, <  2.59,  -3.06,  -8.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.46,  -3.86,  -9.97>, <  3.04,  -2.61, -10.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.61,  -1.35, -10.19>, <  3.04,  -2.61, -10.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.18,  -3.62, -10.45>, <  4.27,  -3.29, -11.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.36,  -2.96, -12.44>, <  4.27,  -3.29, -11.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.18,  -3.62, -10.45>, <  5.63,  -3.17, -11.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.08,  -2.72, -12.92>, <  5.63,  -3.17, -11.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.18,  -3.62, -10.45>, <  4.40,  -2.49, -10.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.61,  -1.35, -10.19>, <  4.40,  -2.49, -10.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.18,  -3.62, -10.45>, <  5.75,  -2.37, -10.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.33,  -1.11, -10.67>, <  5.75,  -2.37, -10.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.18,  -3.62, -10.45>, <  5.31,  -2.82,  -9.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.43,  -2.01,  -8.21>, <  5.31,  -2.82,  -9.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.18,  -3.62, -10.45>, <  6.09,  -3.95,  -9.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -9.32,  -5.71,  -5.59>, <-10.23,  -5.38,  -6.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.18,  -3.62, -10.45>, <  6.54,  -3.50, -10.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -8.42,  -4.81,  -8.05>, < -9.78,  -4.93,  -7.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -7.52,  -3.91, -10.51>, < -6.94,  -2.65, -10.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.37,  -1.40, -10.73>, < -6.94,  -2.65, -10.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.52,  -3.91, -10.51>, < -7.07,  -3.46, -11.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.62,  -3.01, -12.97>, < -7.07,  -3.46, -11.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -7.52,  -3.91, -10.51>, < -7.39,  -3.11,  -9.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -7.26,  -2.30,  -8.27>, < -7.39,  -3.11,  -9.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.52,  -3.91, -10.51>, < -6.16,  -3.79, -10.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.80,  -3.67, -10.99>, < -6.16,  -3.79, -10.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.80,  -3.67, -10.99>, < -5.58,  -2.54, -10.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.37,  -1.40, -10.73>, < -5.58,  -2.54, -10.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.80,  -3.67, -10.99>, < -5.71,  -3.34, -11.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.62,  -3.01, -12.97>, < -5.71,  -3.34, -11.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.80,  -3.67, -10.99>, < -4.67,  -2.87,  -9.87>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.55,  -2.06,  -8.75>, < -4.67,  -2.87,  -9.87>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.80,  -3.67, -10.99>, < -4.35,  -3.22, -12.22>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.90,  -2.77, -13.45>, < -4.35,  -3.22, -12.22>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.80,  -3.67, -10.99>, < -4.22,  -2.42, -11.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.65,  -1.16, -11.21>, < -4.22,  -2.42, -11.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.80,  -3.67, -10.99>, < -3.44,  -3.55, -11.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.08,  -3.43, -11.47>, < -3.44,  -3.55, -11.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.08,  -3.43, -11.47>, < -2.99,  -3.10, -12.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.90,  -2.77, -13.45>, < -2.99,  -3.10, -12.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.08,  -3.43, -11.47>, < -2.87,  -2.30, -11.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.65,  -1.16, -11.21>, < -2.87,  -2.30, -11.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.08,  -3.43, -11.47>, < -1.95,  -2.63, -10.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.83,  -1.83,  -9.23>, < -1.95,  -2.63, -10.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.08,  -3.43, -11.47>, < -1.63,  -2.98, -12.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.18,  -2.53, -13.93>, < -1.63,  -2.98, -12.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.08,  -3.43, -11.47>, < -0.72,  -3.31, -11.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.64,  -3.20, -11.95>, < -0.72,  -3.31, -11.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.08,  -3.43, -11.47>, < -1.51,  -2.18, -11.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.93,  -0.92, -11.69>, < -1.51,  -2.18, -11.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.64,  -3.20, -11.95>, < -0.27,  -2.86, -12.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.18,  -2.53, -13.93>, < -0.27,  -2.86, -12.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.64,  -3.20, -11.95>, <  2.00,  -3.08, -12.19>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.36,  -2.96, -12.44>, <  2.00,  -3.08, -12.19>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.64,  -3.20, -11.95>, < -0.15,  -2.06, -11.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.93,  -0.92, -11.69>, < -0.15,  -2.06, -11.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.64,  -3.20, -11.95>, <  0.76,  -2.39, -10.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.89,  -1.59,  -9.71>, <  0.76,  -2.39, -10.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.64,  -3.20, -11.95>, <  1.21,  -1.94, -12.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.79,  -0.68, -12.17>, <  1.21,  -1.94, -12.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.64,  -3.20, -11.95>, <  1.09,  -2.74, -13.19>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.53,  -2.29, -14.42>, <  1.09,  -2.74, -13.19>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.36,  -2.96, -12.44>, <  4.72,  -2.84, -12.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.08,  -2.72, -12.92>, <  4.72,  -2.84, -12.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.36,  -2.96, -12.44>, <  2.57,  -1.82, -12.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.79,  -0.68, -12.17>, <  2.57,  -1.82, -12.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.36,  -2.96, -12.44>, <  3.48,  -2.15, -11.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.61,  -1.35, -10.19>, <  3.48,  -2.15, -11.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.36,  -2.96, -12.44>, <  3.93,  -1.70, -12.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.51,  -0.45, -12.65>, <  3.93,  -1.70, -12.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.36,  -2.96, -12.44>, <  3.81,  -2.51, -13.67>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.25,  -2.05, -14.90>, <  3.81,  -2.51, -13.67>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.36,  -2.96, -12.44>, <  2.45,  -2.63, -13.43>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.53,  -2.29, -14.42>, <  2.45,  -2.63, -13.43>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.08,  -2.72, -12.92>, <  6.20,  -1.92, -11.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.33,  -1.11, -10.67>, <  6.20,  -1.92, -11.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.08,  -2.72, -12.92>, <  5.29,  -1.58, -12.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.51,  -0.45, -12.65>, <  5.29,  -1.58, -12.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.08,  -2.72, -12.92>, <  6.65,  -1.46, -13.03>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  7.23,  -0.21, -13.14>, <  6.65,  -1.46, -13.03>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.08,  -2.72, -12.92>, <  5.16,  -2.39, -13.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.25,  -2.05, -14.90>, <  5.16,  -2.39, -13.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.08,  -2.72, -12.92>, <  6.52,  -2.27, -14.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.97,  -1.82, -15.38>, <  6.52,  -2.27, -14.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.08,  -2.72, -12.92>, <  7.44,  -2.60, -13.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -7.52,  -3.91, -10.51>, < -8.88,  -4.03, -10.27>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.08,  -2.72, -12.92>, <  6.99,  -3.05, -11.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -8.42,  -4.81,  -8.05>, < -9.33,  -4.48,  -9.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.62,  -3.01, -12.97>, < -6.50,  -2.20, -11.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.37,  -1.40, -10.73>, < -6.50,  -2.20, -11.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.62,  -3.01, -12.97>, < -6.05,  -1.75, -13.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.47,  -0.50, -13.19>, < -6.05,  -1.75, -13.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.62,  -3.01, -12.97>, < -5.26,  -2.89, -13.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.90,  -2.77, -13.45>, < -5.26,  -2.89, -13.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.90,  -2.77, -13.45>, < -4.69,  -1.63, -13.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.47,  -0.50, -13.19>, < -4.69,  -1.63, -13.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.90,  -2.77, -13.45>, < -3.78,  -1.96, -12.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.65,  -1.16, -11.21>, < -3.78,  -1.96, -12.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.90,  -2.77, -13.45>, < -3.33,  -1.51, -13.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.75,  -0.26, -13.67>, < -3.33,  -1.51, -13.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.90,  -2.77, -13.45>, < -3.46,  -2.32, -14.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.01,  -1.87, -15.92>, < -3.46,  -2.32, -14.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.90,  -2.77, -13.45>, < -2.54,  -2.65, -13.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.18,  -2.53, -13.93>, < -2.54,  -2.65, -13.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.18,  -2.53, -13.93>, < -1.97,  -1.39, -13.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.75,  -0.26, -13.67>, < -1.97,  -1.39, -13.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.18,  -2.53, -13.93>, < -2.10,  -2.20, -14.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.01,  -1.87, -15.92>, < -2.10,  -2.20, -14.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.18,  -2.53, -13.93>, < -1.06,  -1.73, -12.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.93,  -0.92, -11.69>, < -1.06,  -1.73, -12.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.18,  -2.53, -13.93>, < -0.61,  -1.28, -14.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.03,  -0.02, -14.15>, < -0.61,  -1.28, -14.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.18,  -2.53, -13.93>, < -0.74,  -2.08, -15.17>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.29,  -1.63, -16.40>, < -0.74,  -2.08, -15.17>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.18,  -2.53, -13.93>, <  0.18,  -2.41, -14.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.53,  -2.29, -14.42>, <  0.18,  -2.41, -14.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.53,  -2.29, -14.42>, <  1.66,  -1.49, -13.29>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.79,  -0.68, -12.17>, <  1.66,  -1.49, -13.29>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.53,  -2.29, -14.42>, <  0.75,  -1.16, -14.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.03,  -0.02, -14.15>, <  0.75,  -1.16, -14.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.53,  -2.29, -14.42>, <  1.98,  -1.84, -15.65>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.43,  -1.39, -16.88>, <  1.98,  -1.84, -15.65>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.53,  -2.29, -14.42>, <  0.62,  -1.96, -15.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.29,  -1.63, -16.40>, <  0.62,  -1.96, -15.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.53,  -2.29, -14.42>, <  2.89,  -2.17, -14.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.25,  -2.05, -14.90>, <  2.89,  -2.17, -14.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  1.53,  -2.29, -14.42>, <  2.11,  -1.04, -14.53>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.69,   0.22, -14.64>, <  2.11,  -1.04, -14.53>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.25,  -2.05, -14.90>, <  4.38,  -1.25, -13.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.51,  -0.45, -12.65>, <  4.38,  -1.25, -13.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.25,  -2.05, -14.90>, <  3.34,  -1.72, -15.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.43,  -1.39, -16.88>, <  3.34,  -1.72, -15.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.25,  -2.05, -14.90>, <  3.47,  -0.92, -14.77>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.69,   0.22, -14.64>, <  3.47,  -0.92, -14.77>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.25,  -2.05, -14.90>, <  4.70,  -1.60, -16.13>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.15,  -1.15, -17.36>, <  4.70,  -1.60, -16.13>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.25,  -2.05, -14.90>, <  4.83,  -0.80, -15.01>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.41,   0.46, -15.12>, <  4.83,  -0.80, -15.01>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.25,  -2.05, -14.90>, <  5.61,  -1.94, -15.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.97,  -1.82, -15.38>, <  5.61,  -1.94, -15.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.97,  -1.82, -15.38>, <  7.10,  -1.01, -14.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  7.23,  -0.21, -13.14>, <  7.10,  -1.01, -14.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.97,  -1.82, -15.38>, <  7.55,  -0.56, -15.49>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  8.13,   0.69, -15.60>, <  7.55,  -0.56, -15.49>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.97,  -1.82, -15.38>, <  6.06,  -1.48, -16.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.15,  -1.15, -17.36>, <  6.06,  -1.48, -16.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.97,  -1.82, -15.38>, <  6.19,  -0.68, -15.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.41,   0.46, -15.12>, <  6.19,  -0.68, -15.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.97,  -1.82, -15.38>, <  7.42,  -1.37, -16.61>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  7.87,  -0.91, -17.84>, <  7.42,  -1.37, -16.61>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.97,  -1.82, -15.38>, <  8.33,  -1.70, -15.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.62,  -3.01, -12.97>, < -7.98,  -3.13, -12.73>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.97,  -1.82, -15.38>, <  7.88,  -2.15, -14.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -7.52,  -3.91, -10.51>, < -8.43,  -3.58, -11.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.73,  -2.10, -15.43>, < -7.09,  -2.22, -15.19>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  7.87,  -0.91, -17.84>, <  9.23,  -0.80, -18.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.73,  -2.10, -15.43>, < -6.51,  -0.97, -15.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  9.03,   1.60, -18.06>, <  9.81,   0.46, -18.19>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.73,  -2.10, -15.43>, < -6.64,  -1.77, -16.42>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.38,  -5.43,  -5.53>, <  4.29,  -5.76,  -4.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.73,  -2.10, -15.43>, < -6.17,  -2.56, -14.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.62,  -3.01, -12.97>, < -6.17,  -2.56, -14.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.73,  -2.10, -15.43>, < -5.60,  -1.30, -14.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.47,  -0.50, -13.19>, < -5.60,  -1.30, -14.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.73,  -2.10, -15.43>, < -4.81,  -2.44, -14.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.90,  -2.77, -13.45>, < -4.81,  -2.44, -14.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.73,  -2.10, -15.43>, < -5.15,  -0.85, -15.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.57,   0.41, -15.65>, < -5.15,  -0.85, -15.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.73,  -2.10, -15.43>, < -4.37,  -1.98, -15.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.01,  -1.87, -15.92>, < -4.37,  -1.98, -15.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -5.73,  -2.10, -15.43>, < -5.28,  -1.65, -16.67>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<-10.22,  -6.62,  -3.12>, <-10.66,  -7.07,  -1.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.01,  -1.87, -15.92>, < -3.79,  -0.73, -15.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.57,   0.41, -15.65>, < -3.79,  -0.73, -15.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.01,  -1.87, -15.92>, < -2.88,  -1.06, -14.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.75,  -0.26, -13.67>, < -2.88,  -1.06, -14.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.01,  -1.87, -15.92>, < -2.43,  -0.61, -16.03>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.85,   0.64, -16.13>, < -2.43,  -0.61, -16.03>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.01,  -1.87, -15.92>, < -1.65,  -1.75, -16.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.29,  -1.63, -16.40>, < -1.65,  -1.75, -16.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.01,  -1.87, -15.92>, < -2.56,  -1.41, -17.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -7.50,  -6.38,  -3.61>, < -7.94,  -6.83,  -2.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -3.01,  -1.87, -15.92>, < -3.92,  -1.53, -16.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<-10.22,  -6.62,  -3.12>, < -9.30,  -6.95,  -2.13>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.29,  -1.63, -16.40>, < -1.07,  -0.49, -16.27>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.85,   0.64, -16.13>, < -1.07,  -0.49, -16.27>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.29,  -1.63, -16.40>, < -0.16,  -0.82, -15.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.03,  -0.02, -14.15>, < -0.16,  -0.82, -15.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.29,  -1.63, -16.40>, <  1.07,  -1.51, -16.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.43,  -1.39, -16.88>, <  1.07,  -1.51, -16.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.29,  -1.63, -16.40>, <  0.29,  -0.37, -16.51>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.87,   0.88, -16.62>, <  0.29,  -0.37, -16.51>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.29,  -1.63, -16.40>, < -1.20,  -1.30, -17.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -7.50,  -6.38,  -3.61>, < -6.58,  -6.71,  -2.61>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -0.29,  -1.63, -16.40>, <  0.16,  -1.18, -17.63>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.78,  -6.14,  -4.09>, < -5.23,  -6.59,  -2.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.43,  -1.39, -16.88>, <  1.65,  -0.25, -16.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.87,   0.88, -16.62>, <  1.65,  -0.25, -16.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.43,  -1.39, -16.88>, <  3.01,  -0.13, -16.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.59,   1.12, -17.10>, <  3.01,  -0.13, -16.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.43,  -1.39, -16.88>, <  2.56,  -0.59, -15.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.69,   0.22, -14.64>, <  2.56,  -0.59, -15.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.43,  -1.39, -16.88>, <  3.79,  -1.27, -17.12>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.15,  -1.15, -17.36>, <  3.79,  -1.27, -17.12>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.43,  -1.39, -16.88>, <  1.52,  -1.06, -17.87>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.78,  -6.14,  -4.09>, < -3.87,  -6.47,  -3.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  2.43,  -1.39, -16.88>, <  2.88,  -0.94, -18.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.06,  -5.90,  -4.57>, < -2.51,  -6.36,  -3.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.15,  -1.15, -17.36>, <  4.37,  -0.02, -17.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.59,   1.12, -17.10>, <  4.37,  -0.02, -17.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.15,  -1.15, -17.36>, <  5.73,   0.10, -17.47>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.31,   1.36, -17.58>, <  5.73,   0.10, -17.47>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.15,  -1.15, -17.36>, <  5.28,  -0.35, -16.24>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.41,   0.46, -15.12>, <  5.28,  -0.35, -16.24>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.15,  -1.15, -17.36>, <  6.51,  -1.03, -17.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  7.87,  -0.91, -17.84>, <  6.51,  -1.03, -17.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.15,  -1.15, -17.36>, <  5.60,  -0.70, -18.59>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.66,  -5.67,  -5.05>, <  0.21,  -6.12,  -3.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.15,  -1.15, -17.36>, <  4.24,  -0.82, -18.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -2.06,  -5.90,  -4.57>, < -1.15,  -6.24,  -3.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  7.87,  -0.91, -17.84>, <  8.00,  -0.11, -16.72>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  8.13,   0.69, -15.60>, <  8.00,  -0.11, -16.72>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  7.87,  -0.91, -17.84>, <  7.09,   0.22, -17.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.31,   1.36, -17.58>, <  7.09,   0.22, -17.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  7.87,  -0.91, -17.84>, <  8.45,   0.34, -17.95>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  9.03,   1.60, -18.06>, <  8.45,   0.34, -17.95>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  7.87,  -0.91, -17.84>, <  6.96,  -0.58, -18.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.66,  -5.67,  -5.05>, <  1.57,  -6.00,  -4.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  7.87,  -0.91, -17.84>, <  8.32,  -0.46, -19.07>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.38,  -5.43,  -5.53>, <  2.93,  -5.88,  -4.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  7.87,  -0.91, -17.84>, <  8.78,  -1.25, -16.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.62,  -3.01, -12.97>, < -7.53,  -2.67, -13.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -9.06,  -4.11,  -3.34>, < -7.70,  -3.99,  -3.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.34,  -3.87,  -3.82>, < -7.70,  -3.99,  -3.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -9.06,  -4.11,  -3.34>, < -8.61,  -3.66,  -4.57>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -8.16,  -3.20,  -5.80>, < -8.61,  -3.66,  -4.57>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -9.06,  -4.11,  -3.34>, < -8.48,  -2.85,  -3.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.91,  -1.60,  -3.56>, < -8.48,  -2.85,  -3.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.34,  -3.87,  -3.82>, < -7.25,  -3.54,  -4.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -8.16,  -3.20,  -5.80>, < -7.25,  -3.54,  -4.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.34,  -3.87,  -3.82>, < -7.12,  -2.73,  -3.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.91,  -1.60,  -3.56>, < -7.12,  -2.73,  -3.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.34,  -3.87,  -3.82>, < -5.89,  -3.42,  -5.05>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.44,  -2.97,  -6.29>, < -5.89,  -3.42,  -5.05>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.34,  -3.87,  -3.82>, < -4.98,  -3.75,  -4.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.62,  -3.63,  -4.31>, < -4.98,  -3.75,  -4.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.34,  -3.87,  -3.82>, < -5.76,  -2.61,  -3.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.19,  -1.36,  -4.04>, < -5.76,  -2.61,  -3.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.62,  -3.63,  -4.31>, < -2.26,  -3.51,  -4.55>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.90,  -3.39,  -4.79>, < -2.26,  -3.51,  -4.55>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.62,  -3.63,  -4.31>, < -3.17,  -3.18,  -5.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.72,  -2.73,  -6.77>, < -3.17,  -3.18,  -5.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.62,  -3.63,  -4.31>, < -4.53,  -3.30,  -5.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.44,  -2.97,  -6.29>, < -4.53,  -3.30,  -5.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.62,  -3.63,  -4.31>, < -4.40,  -2.49,  -4.17>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.19,  -1.36,  -4.04>, < -4.40,  -2.49,  -4.17>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.62,  -3.63,  -4.31>, < -3.04,  -2.38,  -4.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.47,  -1.12,  -4.52>, < -3.04,  -2.38,  -4.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.90,  -3.39,  -4.79>, < -0.45,  -2.94,  -6.02>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.00,  -2.49,  -7.25>, < -0.45,  -2.94,  -6.02>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.90,  -3.39,  -4.79>, < -1.81,  -3.06,  -5.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.72,  -2.73,  -6.77>, < -1.81,  -3.06,  -5.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.90,  -3.39,  -4.79>, < -1.69,  -2.26,  -4.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.47,  -1.12,  -4.52>, < -1.69,  -2.26,  -4.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.90,  -3.39,  -4.79>, < -0.33,  -2.14,  -4.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.25,  -0.88,  -5.01>, < -0.33,  -2.14,  -4.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.90,  -3.39,  -4.79>, <  0.46,  -3.27,  -5.03>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.82,  -3.16,  -5.27>, <  0.46,  -3.27,  -5.03>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.82,  -3.16,  -5.27>, <  0.91,  -2.82,  -6.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.00,  -2.49,  -7.25>, <  0.91,  -2.82,  -6.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.82,  -3.16,  -5.27>, <  1.03,  -2.02,  -5.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.25,  -0.88,  -5.01>, <  1.03,  -2.02,  -5.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.82,  -3.16,  -5.27>, <  2.39,  -1.90,  -5.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.97,  -0.64,  -5.49>, <  2.39,  -1.90,  -5.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.82,  -3.16,  -5.27>, <  2.27,  -2.70,  -6.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.71,  -2.25,  -7.73>, <  2.27,  -2.70,  -6.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.82,  -3.16,  -5.27>, <  3.18,  -3.04,  -5.51>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.54,  -2.92,  -5.75>, <  3.18,  -3.04,  -5.51>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.54,  -2.92,  -5.75>, <  3.75,  -1.78,  -5.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.97,  -0.64,  -5.49>, <  3.75,  -1.78,  -5.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.54,  -2.92,  -5.75>, <  3.63,  -2.58,  -6.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.71,  -2.25,  -7.73>, <  3.63,  -2.58,  -6.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.54,  -2.92,  -5.75>, <  5.11,  -1.66,  -5.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<-10.63,  -1.83,  -3.08>, <-11.20,  -3.09,  -2.97>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.54,  -2.92,  -5.75>, <  4.99,  -2.47,  -6.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.43,  -2.01,  -8.21>, <  4.99,  -2.47,  -6.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.54,  -2.92,  -5.75>, <  5.45,  -3.25,  -4.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.57,   0.41, -15.65>, < -5.48,   0.74, -16.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.54,  -2.92,  -5.75>, <  5.32,  -4.05,  -5.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<-10.22,  -6.62,  -3.12>, <-11.00,  -5.48,  -2.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  4.54,  -2.92,  -5.75>, <  5.90,  -2.80,  -5.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -9.06,  -4.11,  -3.34>, <-10.42,  -4.23,  -3.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -8.16,  -3.20,  -5.80>, < -7.59,  -1.95,  -5.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.01,  -0.69,  -6.02>, < -7.59,  -1.95,  -5.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -8.16,  -3.20,  -5.80>, < -8.03,  -2.40,  -4.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.91,  -1.60,  -3.56>, < -8.03,  -2.40,  -4.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -8.16,  -3.20,  -5.80>, < -6.80,  -3.09,  -6.05>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.44,  -2.97,  -6.29>, < -6.80,  -3.09,  -6.05>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -8.16,  -3.20,  -5.80>, < -7.71,  -2.75,  -7.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.26,  -2.30,  -8.27>, < -7.71,  -2.75,  -7.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.44,  -2.97,  -6.29>, < -6.23,  -1.83,  -6.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.01,  -0.69,  -6.02>, < -6.23,  -1.83,  -6.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.44,  -2.97,  -6.29>, < -4.08,  -2.85,  -6.53>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.72,  -2.73,  -6.77>, < -4.08,  -2.85,  -6.53>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.44,  -2.97,  -6.29>, < -5.32,  -2.16,  -5.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.19,  -1.36,  -4.04>, < -5.32,  -2.16,  -5.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.44,  -2.97,  -6.29>, < -4.87,  -1.71,  -6.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.29,  -0.46,  -6.50>, < -4.87,  -1.71,  -6.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.44,  -2.97,  -6.29>, < -6.35,  -2.63,  -7.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.26,  -2.30,  -8.27>, < -6.35,  -2.63,  -7.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.44,  -2.97,  -6.29>, < -4.99,  -2.51,  -7.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.55,  -2.06,  -8.75>, < -4.99,  -2.51,  -7.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.72,  -2.73,  -6.77>, < -1.36,  -2.61,  -7.01>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.00,  -2.49,  -7.25>, < -1.36,  -2.61,  -7.01>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.72,  -2.73,  -6.77>, < -2.15,  -1.47,  -6.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.57,  -0.22,  -6.99>, < -2.15,  -1.47,  -6.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.72,  -2.73,  -6.77>, < -2.60,  -1.92,  -5.65>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.47,  -1.12,  -4.52>, < -2.60,  -1.92,  -5.65>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.72,  -2.73,  -6.77>, < -3.51,  -1.59,  -6.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.29,  -0.46,  -6.50>, < -3.51,  -1.59,  -6.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.72,  -2.73,  -6.77>, < -3.63,  -2.40,  -7.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.55,  -2.06,  -8.75>, < -3.63,  -2.40,  -7.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.72,  -2.73,  -6.77>, < -2.28,  -2.28,  -8.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.83,  -1.83,  -9.23>, < -2.28,  -2.28,  -8.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.00,  -2.49,  -7.25>, < -0.79,  -1.35,  -7.12>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.57,  -0.22,  -6.99>, < -0.79,  -1.35,  -7.12>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.00,  -2.49,  -7.25>, <  0.12,  -1.69,  -6.13>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.25,  -0.88,  -5.01>, <  0.12,  -1.69,  -6.13>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.00,  -2.49,  -7.25>, < -0.92,  -2.16,  -8.24>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.83,  -1.83,  -9.23>, < -0.92,  -2.16,  -8.24>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.00,  -2.49,  -7.25>, <  0.57,  -1.24,  -7.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.15,   0.02,  -7.47>, <  0.57,  -1.24,  -7.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.00,  -2.49,  -7.25>, <  0.44,  -2.04,  -8.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.89,  -1.59,  -9.71>, <  0.44,  -2.04,  -8.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.00,  -2.49,  -7.25>, <  1.35,  -2.37,  -7.49>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.71,  -2.25,  -7.73>, <  1.35,  -2.37,  -7.49>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.71,  -2.25,  -7.73>, <  1.93,  -1.12,  -7.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.15,   0.02,  -7.47>, <  1.93,  -1.12,  -7.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.71,  -2.25,  -7.73>, <  1.80,  -1.92,  -8.72>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.89,  -1.59,  -9.71>, <  1.80,  -1.92,  -8.72>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.71,  -2.25,  -7.73>, <  2.84,  -1.45,  -6.61>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.97,  -0.64,  -5.49>, <  2.84,  -1.45,  -6.61>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.71,  -2.25,  -7.73>, <  3.16,  -1.80,  -8.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.61,  -1.35, -10.19>, <  3.16,  -1.80,  -8.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.71,  -2.25,  -7.73>, <  3.29,  -1.00,  -7.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.87,   0.26,  -7.95>, <  3.29,  -1.00,  -7.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.71,  -2.25,  -7.73>, <  4.07,  -2.13,  -7.97>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.43,  -2.01,  -8.21>, <  4.07,  -2.13,  -7.97>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.43,  -2.01,  -8.21>, <  4.52,  -1.68,  -9.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.61,  -1.35, -10.19>, <  4.52,  -1.68,  -9.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.43,  -2.01,  -8.21>, <  5.56,  -1.21,  -7.09>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<-10.63,  -1.83,  -3.08>, <-10.75,  -2.64,  -4.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.43,  -2.01,  -8.21>, <  6.01,  -0.76,  -8.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -9.73,  -0.93,  -5.54>, <-10.31,  -2.19,  -5.43>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.43,  -2.01,  -8.21>, <  4.65,  -0.88,  -8.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.87,   0.26,  -7.95>, <  4.65,  -0.88,  -8.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.43,  -2.01,  -8.21>, <  5.88,  -1.56,  -9.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.33,  -1.11, -10.67>, <  5.88,  -1.56,  -9.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.43,  -2.01,  -8.21>, <  6.22,  -3.15,  -8.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -9.32,  -5.71,  -5.59>, <-10.10,  -4.58,  -5.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  5.43,  -2.01,  -8.21>, <  6.79,  -1.90,  -8.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -8.16,  -3.20,  -5.80>, < -9.52,  -3.32,  -5.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.43,  -2.01,  -8.21>, <  6.34,  -2.35,  -7.22>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -9.06,  -4.11,  -3.34>, < -9.97,  -3.77,  -4.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.26,  -2.30,  -8.27>, < -7.14,  -1.50,  -7.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.01,  -0.69,  -6.02>, < -7.14,  -1.50,  -7.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.26,  -2.30,  -8.27>, < -6.82,  -1.85,  -9.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.37,  -1.40, -10.73>, < -6.82,  -1.85,  -9.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.26,  -2.30,  -8.27>, < -5.91,  -2.18,  -8.51>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.55,  -2.06,  -8.75>, < -5.91,  -2.18,  -8.51>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.26,  -2.30,  -8.27>, < -6.69,  -1.05,  -8.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.11,   0.21,  -8.49>, < -6.69,  -1.05,  -8.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.55,  -2.06,  -8.75>, < -4.42,  -1.26,  -7.63>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.29,  -0.46,  -6.50>, < -4.42,  -1.26,  -7.63>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.55,  -2.06,  -8.75>, < -5.46,  -1.73,  -9.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.37,  -1.40, -10.73>, < -5.46,  -1.73,  -9.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.55,  -2.06,  -8.75>, < -4.10,  -1.61,  -9.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.65,  -1.16, -11.21>, < -4.10,  -1.61,  -9.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.55,  -2.06,  -8.75>, < -3.19,  -1.94,  -8.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.83,  -1.83,  -9.23>, < -3.19,  -1.94,  -8.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.55,  -2.06,  -8.75>, < -5.33,  -0.93,  -8.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.11,   0.21,  -8.49>, < -5.33,  -0.93,  -8.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.55,  -2.06,  -8.75>, < -3.97,  -0.81,  -8.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.39,   0.45,  -8.97>, < -3.97,  -0.81,  -8.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.83,  -1.83,  -9.23>, < -1.70,  -1.02,  -8.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.57,  -0.22,  -6.99>, < -1.70,  -1.02,  -8.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.83,  -1.83,  -9.23>, < -2.74,  -1.49, -10.22>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.65,  -1.16, -11.21>, < -2.74,  -1.49, -10.22>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.83,  -1.83,  -9.23>, < -1.25,  -0.57,  -9.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.67,   0.68,  -9.45>, < -1.25,  -0.57,  -9.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.83,  -1.83,  -9.23>, < -2.61,  -0.69,  -9.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.39,   0.45,  -8.97>, < -2.61,  -0.69,  -9.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.83,  -1.83,  -9.23>, < -1.38,  -1.37, -10.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.93,  -0.92, -11.69>, < -1.38,  -1.37, -10.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.83,  -1.83,  -9.23>, < -0.47,  -1.71,  -9.47>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.89,  -1.59,  -9.71>, < -0.47,  -1.71,  -9.47>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.89,  -1.59,  -9.71>, <  0.11,  -0.45,  -9.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.67,   0.68,  -9.45>, <  0.11,  -0.45,  -9.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.89,  -1.59,  -9.71>, <  1.02,  -0.78,  -8.59>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.15,   0.02,  -7.47>, <  1.02,  -0.78,  -8.59>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.89,  -1.59,  -9.71>, < -0.02,  -1.26, -10.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.93,  -0.92, -11.69>, < -0.02,  -1.26, -10.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.89,  -1.59,  -9.71>, <  1.47,  -0.33,  -9.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.05,   0.92,  -9.93>, <  1.47,  -0.33,  -9.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.89,  -1.59,  -9.71>, <  1.34,  -1.14, -10.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.79,  -0.68, -12.17>, <  1.34,  -1.14, -10.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.89,  -1.59,  -9.71>, <  2.25,  -1.47,  -9.95>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.61,  -1.35, -10.19>, <  2.25,  -1.47,  -9.95>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.61,  -1.35, -10.19>, <  2.83,  -0.21, -10.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.05,   0.92,  -9.93>, <  2.83,  -0.21, -10.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.61,  -1.35, -10.19>, <  2.70,  -1.02, -11.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.79,  -0.68, -12.17>, <  2.70,  -1.02, -11.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.61,  -1.35, -10.19>, <  3.74,  -0.55,  -9.07>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.87,   0.26,  -7.95>, <  3.74,  -0.55,  -9.07>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.61,  -1.35, -10.19>, <  4.19,  -0.09, -10.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.77,   1.16, -10.41>, <  4.19,  -0.09, -10.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.61,  -1.35, -10.19>, <  4.97,  -1.23, -10.43>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.33,  -1.11, -10.67>, <  4.97,  -1.23, -10.43>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.61,  -1.35, -10.19>, <  4.06,  -0.90, -11.42>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.51,  -0.45, -12.65>, <  4.06,  -0.90, -11.42>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.33,  -1.11, -10.67>, <  6.46,  -0.31,  -9.55>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -9.73,  -0.93,  -5.54>, < -9.86,  -1.74,  -6.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.33,  -1.11, -10.67>, <  6.91,   0.14, -10.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -8.83,  -0.03,  -8.00>, < -9.41,  -1.28,  -7.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.33,  -1.11, -10.67>, <  5.55,   0.02, -10.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.77,   1.16, -10.41>, <  5.55,   0.02, -10.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.33,  -1.11, -10.67>, <  5.42,  -0.78, -11.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.51,  -0.45, -12.65>, <  5.42,  -0.78, -11.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.33,  -1.11, -10.67>, <  6.78,  -0.66, -11.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  7.23,  -0.21, -13.14>, <  6.78,  -0.66, -11.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.33,  -1.11, -10.67>, <  7.24,  -1.44,  -9.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -8.16,  -3.20,  -5.80>, < -9.07,  -2.87,  -6.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.33,  -1.11, -10.67>, <  7.69,  -0.99, -10.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.26,  -2.30,  -8.27>, < -8.62,  -2.42,  -8.03>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.33,  -1.11, -10.67>, <  7.11,  -2.25, -10.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -8.42,  -4.81,  -8.05>, < -9.20,  -3.68,  -7.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -6.37,  -1.40, -10.73>, < -5.92,  -0.95, -11.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.47,  -0.50, -13.19>, < -5.92,  -0.95, -11.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.37,  -1.40, -10.73>, < -5.01,  -1.28, -10.97>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.65,  -1.16, -11.21>, < -5.01,  -1.28, -10.97>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.37,  -1.40, -10.73>, < -6.24,  -0.59,  -9.61>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.11,   0.21,  -8.49>, < -6.24,  -0.59,  -9.61>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.37,  -1.40, -10.73>, < -5.79,  -0.14, -10.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.21,   1.11, -10.95>, < -5.79,  -0.14, -10.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.65,  -1.16, -11.21>, < -4.56,  -0.83, -12.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.47,  -0.50, -13.19>, < -4.56,  -0.83, -12.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.65,  -1.16, -11.21>, < -3.20,  -0.71, -12.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.75,  -0.26, -13.67>, < -3.20,  -0.71, -12.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.65,  -1.16, -11.21>, < -3.52,  -0.36, -10.09>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.39,   0.45,  -8.97>, < -3.52,  -0.36, -10.09>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.65,  -1.16, -11.21>, < -4.43,  -0.02, -11.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.21,   1.11, -10.95>, < -4.43,  -0.02, -11.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.65,  -1.16, -11.21>, < -3.07,   0.09, -11.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.49,   1.35, -11.43>, < -3.07,   0.09, -11.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.65,  -1.16, -11.21>, < -2.29,  -1.04, -11.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.93,  -0.92, -11.69>, < -2.29,  -1.04, -11.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.93,  -0.92, -11.69>, < -1.84,  -0.59, -12.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.75,  -0.26, -13.67>, < -1.84,  -0.59, -12.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.93,  -0.92, -11.69>, < -0.80,  -0.12, -10.57>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.67,   0.68,  -9.45>, < -0.80,  -0.12, -10.57>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.93,  -0.92, -11.69>, < -1.71,   0.21, -11.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.49,   1.35, -11.43>, < -1.71,   0.21, -11.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.93,  -0.92, -11.69>, <  0.43,  -0.80, -11.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.79,  -0.68, -12.17>, <  0.43,  -0.80, -11.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.93,  -0.92, -11.69>, < -0.48,  -0.47, -12.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.03,  -0.02, -14.15>, < -0.48,  -0.47, -12.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.93,  -0.92, -11.69>, < -0.35,   0.33, -11.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.23,   1.59, -11.91>, < -0.35,   0.33, -11.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.79,  -0.68, -12.17>, <  1.92,   0.12, -11.05>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.05,   0.92,  -9.93>, <  1.92,   0.12, -11.05>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.79,  -0.68, -12.17>, <  3.15,  -0.57, -12.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.51,  -0.45, -12.65>, <  3.15,  -0.57, -12.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.79,  -0.68, -12.17>, <  0.88,  -0.35, -13.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.03,  -0.02, -14.15>, <  0.88,  -0.35, -13.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.79,  -0.68, -12.17>, <  2.24,  -0.23, -13.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.69,   0.22, -14.64>, <  2.24,  -0.23, -13.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.79,  -0.68, -12.17>, <  2.37,   0.57, -12.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.95,   1.83, -12.39>, <  2.37,   0.57, -12.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.79,  -0.68, -12.17>, <  1.01,   0.45, -12.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.23,   1.59, -11.91>, <  1.01,   0.45, -12.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.51,  -0.45, -12.65>, <  4.64,   0.36, -11.53>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.77,   1.16, -10.41>, <  4.64,   0.36, -11.53>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.51,  -0.45, -12.65>, <  5.87,  -0.33, -12.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  7.23,  -0.21, -13.14>, <  5.87,  -0.33, -12.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.51,  -0.45, -12.65>, <  3.60,  -0.11, -13.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.69,   0.22, -14.64>, <  3.60,  -0.11, -13.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.51,  -0.45, -12.65>, <  3.73,   0.69, -12.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.95,   1.83, -12.39>, <  3.73,   0.69, -12.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.51,  -0.45, -12.65>, <  4.96,   0.00, -13.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.41,   0.46, -15.12>, <  4.96,   0.00, -13.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.51,  -0.45, -12.65>, <  5.09,   0.81, -12.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.66,   2.06, -12.87>, <  5.09,   0.81, -12.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  7.23,  -0.21, -13.14>, <  7.36,   0.59, -12.01>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -8.83,  -0.03,  -8.00>, < -8.96,  -0.83,  -9.13>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  7.23,  -0.21, -13.14>, <  7.68,   0.24, -14.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  8.13,   0.69, -15.60>, <  7.68,   0.24, -14.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  7.23,  -0.21, -13.14>, <  6.32,   0.12, -14.13>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.41,   0.46, -15.12>, <  6.32,   0.12, -14.13>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  7.23,  -0.21, -13.14>, <  7.81,   1.05, -13.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.93,   0.87, -10.47>, < -8.51,  -0.38, -10.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  7.23,  -0.21, -13.14>, <  6.45,   0.93, -13.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.66,   2.06, -12.87>, <  6.45,   0.93, -13.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  7.23,  -0.21, -13.14>, <  8.59,  -0.09, -13.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.37,  -1.40, -10.73>, < -7.73,  -1.52, -10.49>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  7.23,  -0.21, -13.14>, <  8.01,  -1.35, -13.27>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.52,  -3.91, -10.51>, < -8.30,  -2.77, -10.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  7.23,  -0.21, -13.14>, <  8.14,  -0.54, -12.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.26,  -2.30,  -8.27>, < -8.18,  -1.97,  -9.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.47,  -0.50, -13.19>, < -5.02,  -0.04, -14.42>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.57,   0.41, -15.65>, < -5.02,  -0.04, -14.42>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.47,  -0.50, -13.19>, < -4.11,  -0.38, -13.43>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.75,  -0.26, -13.67>, < -4.11,  -0.38, -13.43>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.47,  -0.50, -13.19>, < -5.34,   0.31, -12.07>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.21,   1.11, -10.95>, < -5.34,   0.31, -12.07>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.47,  -0.50, -13.19>, < -4.89,   0.76, -13.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.31,   2.01, -13.41>, < -4.89,   0.76, -13.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.75,  -0.26, -13.67>, < -3.66,   0.07, -14.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.57,   0.41, -15.65>, < -3.66,   0.07, -14.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.75,  -0.26, -13.67>, < -2.30,   0.19, -14.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.85,   0.64, -16.13>, < -2.30,   0.19, -14.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.75,  -0.26, -13.67>, < -2.62,   0.55, -12.55>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.49,   1.35, -11.43>, < -2.62,   0.55, -12.55>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.75,  -0.26, -13.67>, < -3.53,   0.88, -13.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.31,   2.01, -13.41>, < -3.53,   0.88, -13.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.75,  -0.26, -13.67>, < -1.39,  -0.14, -13.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.03,  -0.02, -14.15>, < -1.39,  -0.14, -13.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.75,  -0.26, -13.67>, < -2.17,   1.00, -13.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.60,   2.25, -13.89>, < -2.17,   1.00, -13.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.03,  -0.02, -14.15>, < -0.94,   0.31, -15.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.85,   0.64, -16.13>, < -0.94,   0.31, -15.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.03,  -0.02, -14.15>, <  0.42,   0.43, -15.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.87,   0.88, -16.62>, <  0.42,   0.43, -15.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.03,  -0.02, -14.15>, <  1.33,   0.10, -14.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.69,   0.22, -14.64>, <  1.33,   0.10, -14.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.03,  -0.02, -14.15>, < -0.81,   1.12, -14.02>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.60,   2.25, -13.89>, < -0.81,   1.12, -14.02>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.03,  -0.02, -14.15>, <  0.55,   1.24, -14.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.12,   2.49, -14.37>, <  0.55,   1.24, -14.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.03,  -0.02, -14.15>, <  0.10,   0.78, -13.03>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.23,   1.59, -11.91>, <  0.10,   0.78, -13.03>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.69,   0.22, -14.64>, <  1.78,   0.55, -15.63>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.87,   0.88, -16.62>, <  1.78,   0.55, -15.63>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.69,   0.22, -14.64>, <  3.14,   0.67, -15.87>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.59,   1.12, -17.10>, <  3.14,   0.67, -15.87>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.69,   0.22, -14.64>, <  3.27,   1.47, -14.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.84,   2.73, -14.85>, <  3.27,   1.47, -14.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.69,   0.22, -14.64>, <  1.91,   1.35, -14.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.12,   2.49, -14.37>, <  1.91,   1.35, -14.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.69,   0.22, -14.64>, <  2.82,   1.02, -13.51>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.95,   1.83, -12.39>, <  2.82,   1.02, -13.51>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.69,   0.22, -14.64>, <  4.05,   0.34, -14.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.41,   0.46, -15.12>, <  4.05,   0.34, -14.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.41,   0.46, -15.12>, <  4.50,   0.79, -16.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.59,   1.12, -17.10>, <  4.50,   0.79, -16.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.41,   0.46, -15.12>, <  4.63,   1.59, -14.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.84,   2.73, -14.85>, <  4.63,   1.59, -14.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.41,   0.46, -15.12>, <  6.77,   0.57, -15.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  8.13,   0.69, -15.60>, <  6.77,   0.57, -15.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.41,   0.46, -15.12>, <  5.86,   0.91, -16.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.31,   1.36, -17.58>, <  5.86,   0.91, -16.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.41,   0.46, -15.12>, <  5.54,   1.26, -13.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  5.66,   2.06, -12.87>, <  5.54,   1.26, -13.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.41,   0.46, -15.12>, <  5.99,   1.71, -15.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.56,   2.97, -15.34>, <  5.99,   1.71, -15.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  8.13,   0.69, -15.60>, <  7.22,   1.03, -16.59>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.31,   1.36, -17.58>, <  7.22,   1.03, -16.59>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  8.13,   0.69, -15.60>, <  8.58,   1.14, -16.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  9.03,   1.60, -18.06>, <  8.58,   1.14, -16.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  8.13,   0.69, -15.60>, <  8.70,   1.95, -15.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.03,   1.78, -12.93>, < -7.61,   0.52, -12.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  8.13,   0.69, -15.60>, <  8.26,   1.50, -14.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.93,   0.87, -10.47>, < -8.06,   0.07, -11.59>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  8.13,   0.69, -15.60>, <  7.35,   1.83, -15.47>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.56,   2.97, -15.34>, <  7.35,   1.83, -15.47>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  8.13,   0.69, -15.60>, <  9.04,   0.36, -14.61>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.37,  -1.40, -10.73>, < -7.28,  -1.07, -11.72>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  8.13,   0.69, -15.60>, <  8.91,  -0.44, -15.73>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.62,  -3.01, -12.97>, < -7.41,  -1.87, -12.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  8.13,   0.69, -15.60>, <  9.49,   0.81, -15.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.47,  -0.50, -13.19>, < -6.83,  -0.61, -12.95>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.57,   0.41, -15.65>, < -3.21,   0.53, -15.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.85,   0.64, -16.13>, < -3.21,   0.53, -15.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.57,   0.41, -15.65>, < -4.44,   1.21, -14.53>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.31,   2.01, -13.41>, < -4.44,   1.21, -14.53>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.57,   0.41, -15.65>, < -3.99,   1.66, -15.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.42,   2.92, -15.87>, < -3.99,   1.66, -15.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.57,   0.41, -15.65>, < -4.70,  -0.40, -16.77>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<-10.22,  -6.62,  -3.12>, <-10.09,  -5.81,  -2.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -4.57,   0.41, -15.65>, < -4.12,   0.86, -16.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -9.06,  -4.11,  -3.34>, < -9.51,  -4.56,  -2.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.85,   0.64, -16.13>, < -2.63,   1.78, -16.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.42,   2.92, -15.87>, < -2.63,   1.78, -16.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.85,   0.64, -16.13>, < -0.49,   0.76, -16.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.87,   0.88, -16.62>, < -0.49,   0.76, -16.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.85,   0.64, -16.13>, < -1.72,   1.45, -15.01>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.60,   2.25, -13.89>, < -1.72,   1.45, -15.01>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.85,   0.64, -16.13>, < -1.27,   1.90, -16.24>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.70,   3.16, -16.35>, < -1.27,   1.90, -16.24>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.85,   0.64, -16.13>, < -1.98,  -0.16, -17.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.50,  -6.38,  -3.61>, < -7.37,  -5.58,  -2.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {< -1.85,   0.64, -16.13>, < -1.40,   1.10, -17.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.34,  -3.87,  -3.82>, < -6.79,  -4.32,  -2.59>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -1.85,   0.64, -16.13>, < -2.76,   0.98, -17.12>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -9.06,  -4.11,  -3.34>, < -8.15,  -4.44,  -2.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.87,   0.88, -16.62>, <  2.23,   1.00, -16.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.59,   1.12, -17.10>, <  2.23,   1.00, -16.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.87,   0.88, -16.62>, <  1.44,   2.14, -16.73>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.02,   3.39, -16.83>, <  1.44,   2.14, -16.73>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.87,   0.88, -16.62>, <  1.00,   1.69, -15.49>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.12,   2.49, -14.37>, <  1.00,   1.69, -15.49>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.87,   0.88, -16.62>, <  0.09,   2.02, -16.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.70,   3.16, -16.35>, <  0.09,   2.02, -16.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.87,   0.88, -16.62>, < -0.04,   1.21, -17.61>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.34,  -3.87,  -3.82>, < -5.43,  -4.20,  -2.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.87,   0.88, -16.62>, <  0.74,   0.08, -17.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.78,  -6.14,  -4.09>, < -4.65,  -5.34,  -2.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  0.87,   0.88, -16.62>, <  1.32,   1.33, -17.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.62,  -3.63,  -4.31>, < -4.07,  -4.08,  -3.07>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.59,   1.12, -17.10>, <  3.72,   1.92, -15.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.84,   2.73, -14.85>, <  3.72,   1.92, -15.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.59,   1.12, -17.10>, <  2.80,   2.26, -16.97>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.02,   3.39, -16.83>, <  2.80,   2.26, -16.97>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.59,   1.12, -17.10>, <  4.95,   1.24, -17.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.31,   1.36, -17.58>, <  4.95,   1.24, -17.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.59,   1.12, -17.10>, <  4.16,   2.38, -17.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.74,   3.63, -17.32>, <  4.16,   2.38, -17.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.59,   1.12, -17.10>, <  4.04,   1.57, -18.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.90,  -3.39,  -4.79>, < -1.35,  -3.84,  -3.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.59,   1.12, -17.10>, <  3.46,   0.32, -18.22>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -2.06,  -5.90,  -4.57>, < -1.93,  -5.10,  -3.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  3.59,   1.12, -17.10>, <  2.68,   1.45, -18.09>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.62,  -3.63,  -4.31>, < -2.71,  -3.96,  -3.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.31,   1.36, -17.58>, <  7.67,   1.48, -17.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  9.03,   1.60, -18.06>, <  7.67,   1.48, -17.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.31,   1.36, -17.58>, <  6.88,   2.61, -17.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  7.46,   3.87, -17.80>, <  6.88,   2.61, -17.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.31,   1.36, -17.58>, <  6.43,   2.16, -16.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.56,   2.97, -15.34>, <  6.43,   2.16, -16.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.31,   1.36, -17.58>, <  5.52,   2.49, -17.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.74,   3.63, -17.32>, <  5.52,   2.49, -17.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.31,   1.36, -17.58>, <  5.40,   1.69, -18.57>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.90,  -3.39,  -4.79>, <  0.01,  -3.73,  -3.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  6.31,   1.36, -17.58>, <  6.18,   0.55, -18.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  0.66,  -5.67,  -5.05>, <  0.79,  -4.86,  -3.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  6.31,   1.36, -17.58>, <  6.76,   1.81, -18.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.82,  -3.16,  -5.27>, <  1.37,  -3.61,  -4.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  9.03,   1.60, -18.06>, <  9.15,   2.40, -16.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.03,   1.78, -12.93>, < -7.16,   0.97, -14.05>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  9.03,   1.60, -18.06>, <  9.60,   2.85, -18.17>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.14,   2.68, -15.39>, < -6.71,   1.42, -15.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  9.03,   1.60, -18.06>, <  8.24,   2.73, -17.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  7.46,   3.87, -17.80>, <  8.24,   2.73, -17.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  9.03,   1.60, -18.06>, <  8.90,   0.79, -19.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  3.38,  -5.43,  -5.53>, <  3.51,  -4.62,  -4.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{ase2}}}
cylinder {<  9.03,   1.60, -18.06>, <  8.11,   1.93, -19.05>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  1.82,  -3.16,  -5.27>, <  2.73,  -3.49,  -4.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  9.03,   1.60, -18.06>, <  9.47,   2.05, -19.29>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.54,  -2.92,  -5.75>, <  4.09,  -3.37,  -4.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  9.03,   1.60, -18.06>, <  9.94,   1.26, -17.07>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -5.47,  -0.50, -13.19>, < -6.38,  -0.16, -14.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  9.03,   1.60, -18.06>, < 10.39,   1.72, -18.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -4.57,   0.41, -15.65>, < -5.93,   0.29, -15.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<-10.63,  -1.83,  -3.08>, <-11.99,  -1.95,  -2.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.97,  -0.64,  -5.49>, <  4.33,  -0.53,  -5.73>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<-10.63,  -1.83,  -3.08>, <-11.41,  -0.70,  -2.95>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.13,   1.87,  -5.71>, <  4.91,   0.73,  -5.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<-10.63,  -1.83,  -3.08>, <-10.18,  -1.38,  -4.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -9.73,  -0.93,  -5.54>, <-10.18,  -1.38,  -4.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<-10.63,  -1.83,  -3.08>, <-11.54,  -1.50,  -4.07>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.87,   0.26,  -7.95>, <  4.78,  -0.07,  -6.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<-10.63,  -1.83,  -3.08>, < -9.72,  -2.17,  -2.09>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.42,   2.92, -15.87>, < -4.33,   3.25, -16.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<-10.63,  -1.83,  -3.08>, < -9.84,  -2.97,  -3.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -9.06,  -4.11,  -3.34>, < -9.84,  -2.97,  -3.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<-10.63,  -1.83,  -3.08>, < -9.27,  -1.72,  -3.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.91,  -1.60,  -3.56>, < -9.27,  -1.72,  -3.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<-10.63,  -1.83,  -3.08>, <-10.50,  -1.03,  -1.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<-10.37,  -0.23,  -0.84>, <-10.50,  -1.03,  -1.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<-10.63,  -1.83,  -3.08>, <-10.05,  -0.58,  -3.19>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -9.47,   0.68,  -3.30>, <-10.05,  -0.58,  -3.19>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.91,  -1.60,  -3.56>, < -7.46,  -1.14,  -4.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.01,  -0.69,  -6.02>, < -7.46,  -1.14,  -4.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.91,  -1.60,  -3.56>, < -7.78,  -0.79,  -2.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.65,   0.01,  -1.32>, < -7.78,  -0.79,  -2.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.91,  -1.60,  -3.56>, < -7.33,  -0.34,  -3.67>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.75,   0.91,  -3.78>, < -7.33,  -0.34,  -3.67>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.91,  -1.60,  -3.56>, < -8.69,  -0.46,  -3.43>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -9.47,   0.68,  -3.30>, < -8.69,  -0.46,  -3.43>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.91,  -1.60,  -3.56>, < -6.55,  -1.48,  -3.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.19,  -1.36,  -4.04>, < -6.55,  -1.48,  -3.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.19,  -1.36,  -4.04>, < -6.10,  -1.03,  -5.03>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.01,  -0.69,  -6.02>, < -6.10,  -1.03,  -5.03>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.19,  -1.36,  -4.04>, < -5.97,  -0.22,  -3.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.75,   0.91,  -3.78>, < -5.97,  -0.22,  -3.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.19,  -1.36,  -4.04>, < -4.61,  -0.10,  -4.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.03,   1.15,  -4.26>, < -4.61,  -0.10,  -4.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.19,  -1.36,  -4.04>, < -3.83,  -1.24,  -4.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.47,  -1.12,  -4.52>, < -3.83,  -1.24,  -4.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.19,  -1.36,  -4.04>, < -4.74,  -0.91,  -5.27>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.29,  -0.46,  -6.50>, < -4.74,  -0.91,  -5.27>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.19,  -1.36,  -4.04>, < -5.06,  -0.55,  -2.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.93,   0.25,  -1.80>, < -5.06,  -0.55,  -2.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.47,  -1.12,  -4.52>, < -2.02,  -0.67,  -5.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.57,  -0.22,  -6.99>, < -2.02,  -0.67,  -5.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.47,  -1.12,  -4.52>, < -3.25,   0.02,  -4.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.03,   1.15,  -4.26>, < -3.25,   0.02,  -4.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.47,  -1.12,  -4.52>, < -1.89,   0.13,  -4.63>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.31,   1.39,  -4.74>, < -1.89,   0.13,  -4.63>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.47,  -1.12,  -4.52>, < -3.38,  -0.79,  -5.51>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.29,  -0.46,  -6.50>, < -3.38,  -0.79,  -5.51>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.47,  -1.12,  -4.52>, < -2.34,  -0.32,  -3.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.21,   0.49,  -2.28>, < -2.34,  -0.32,  -3.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.47,  -1.12,  -4.52>, < -1.11,  -1.00,  -4.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.25,  -0.88,  -5.01>, < -1.11,  -1.00,  -4.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.25,  -0.88,  -5.01>, < -0.66,  -0.55,  -6.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.57,  -0.22,  -6.99>, < -0.66,  -0.55,  -6.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.25,  -0.88,  -5.01>, <  0.38,  -0.08,  -3.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.51,   0.73,  -2.76>, <  0.38,  -0.08,  -3.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.25,  -0.88,  -5.01>, < -0.53,   0.25,  -4.87>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.31,   1.39,  -4.74>, < -0.53,   0.25,  -4.87>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.25,  -0.88,  -5.01>, <  0.70,  -0.43,  -6.24>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.15,   0.02,  -7.47>, <  0.70,  -0.43,  -6.24>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.25,  -0.88,  -5.01>, <  0.83,   0.37,  -5.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.41,   1.63,  -5.22>, <  0.83,   0.37,  -5.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.25,  -0.88,  -5.01>, <  1.61,  -0.76,  -5.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.97,  -0.64,  -5.49>, <  1.61,  -0.76,  -5.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.97,  -0.64,  -5.49>, <  2.06,  -0.31,  -6.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.15,   0.02,  -7.47>, <  2.06,  -0.31,  -6.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.97,  -0.64,  -5.49>, <  2.19,   0.49,  -5.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.41,   1.63,  -5.22>, <  2.19,   0.49,  -5.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.97,  -0.64,  -5.49>, <  3.10,   0.16,  -4.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.23,   0.96,  -3.24>, <  3.10,   0.16,  -4.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.97,  -0.64,  -5.49>, <  3.55,   0.61,  -5.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.13,   1.87,  -5.71>, <  3.55,   0.61,  -5.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.97,  -0.64,  -5.49>, <  3.42,  -0.19,  -6.72>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.87,   0.26,  -7.95>, <  3.42,  -0.19,  -6.72>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -9.73,  -0.93,  -5.54>, <-10.51,   0.20,  -5.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.02,   2.77,  -8.17>, <  5.81,   1.63,  -8.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -9.73,  -0.93,  -5.54>, <-11.09,  -1.05,  -5.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.87,   0.26,  -7.95>, <  5.23,   0.38,  -8.19>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -9.73,  -0.93,  -5.54>, < -9.28,  -0.48,  -6.77>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -8.83,  -0.03,  -8.00>, < -9.28,  -0.48,  -6.77>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -9.73,  -0.93,  -5.54>, <-10.64,  -0.60,  -6.53>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.77,   1.16, -10.41>, <  5.68,   0.83,  -9.42>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -9.73,  -0.93,  -5.54>, < -8.95,  -2.07,  -5.67>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -8.16,  -3.20,  -5.80>, < -8.95,  -2.07,  -5.67>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -9.73,  -0.93,  -5.54>, < -8.37,  -0.81,  -5.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.01,  -0.69,  -6.02>, < -8.37,  -0.81,  -5.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -9.73,  -0.93,  -5.54>, < -8.82,  -1.26,  -4.55>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.91,  -1.60,  -3.56>, < -8.82,  -1.26,  -4.55>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -9.73,  -0.93,  -5.54>, < -9.60,  -0.13,  -4.42>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -9.47,   0.68,  -3.30>, < -9.60,  -0.13,  -4.42>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -9.73,  -0.93,  -5.54>, < -9.15,   0.32,  -5.65>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -8.57,   1.58,  -5.76>, < -9.15,   0.32,  -5.65>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.01,  -0.69,  -6.02>, < -6.88,   0.11,  -4.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.75,   0.91,  -3.78>, < -6.88,   0.11,  -4.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.01,  -0.69,  -6.02>, < -5.65,  -0.57,  -6.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.29,  -0.46,  -6.50>, < -5.65,  -0.57,  -6.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.01,  -0.69,  -6.02>, < -6.56,  -0.24,  -7.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.11,   0.21,  -8.49>, < -6.56,  -0.24,  -7.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.01,  -0.69,  -6.02>, < -7.79,   0.44,  -5.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -8.57,   1.58,  -5.76>, < -7.79,   0.44,  -5.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.01,  -0.69,  -6.02>, < -6.43,   0.56,  -6.13>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.85,   1.82,  -6.24>, < -6.43,   0.56,  -6.13>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.29,  -0.46,  -6.50>, < -2.93,  -0.34,  -6.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.57,  -0.22,  -6.99>, < -2.93,  -0.34,  -6.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.29,  -0.46,  -6.50>, < -4.16,   0.35,  -5.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.03,   1.15,  -4.26>, < -4.16,   0.35,  -5.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.29,  -0.46,  -6.50>, < -5.20,  -0.12,  -7.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.11,   0.21,  -8.49>, < -5.20,  -0.12,  -7.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.29,  -0.46,  -6.50>, < -3.84,  -0.00,  -7.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.39,   0.45,  -8.97>, < -3.84,  -0.00,  -7.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.29,  -0.46,  -6.50>, < -5.07,   0.68,  -6.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.85,   1.82,  -6.24>, < -5.07,   0.68,  -6.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.29,  -0.46,  -6.50>, < -3.71,   0.80,  -6.61>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.13,   2.05,  -6.72>, < -3.71,   0.80,  -6.61>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.57,  -0.22,  -6.99>, < -1.44,   0.59,  -5.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.31,   1.39,  -4.74>, < -1.44,   0.59,  -5.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.57,  -0.22,  -6.99>, < -1.12,   0.23,  -8.22>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.67,   0.68,  -9.45>, < -1.12,   0.23,  -8.22>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.57,  -0.22,  -6.99>, < -2.48,   0.11,  -7.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.39,   0.45,  -8.97>, < -2.48,   0.11,  -7.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.57,  -0.22,  -6.99>, < -2.35,   0.92,  -6.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.13,   2.05,  -6.72>, < -2.35,   0.92,  -6.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.57,  -0.22,  -6.99>, < -0.99,   1.04,  -7.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.42,   2.29,  -7.21>, < -0.99,   1.04,  -7.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.57,  -0.22,  -6.99>, < -0.21,  -0.10,  -7.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.15,   0.02,  -7.47>, < -0.21,  -0.10,  -7.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.15,   0.02,  -7.47>, <  0.24,   0.35,  -8.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.67,   0.68,  -9.45>, <  0.24,   0.35,  -8.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.15,   0.02,  -7.47>, <  0.37,   1.16,  -7.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.42,   2.29,  -7.21>, <  0.37,   1.16,  -7.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.15,   0.02,  -7.47>, <  1.28,   0.82,  -6.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.41,   1.63,  -5.22>, <  1.28,   0.82,  -6.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.15,   0.02,  -7.47>, <  1.60,   0.47,  -8.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.05,   0.92,  -9.93>, <  1.60,   0.47,  -8.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.15,   0.02,  -7.47>, <  1.73,   1.28,  -7.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.30,   2.53,  -7.69>, <  1.73,   1.28,  -7.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.15,   0.02,  -7.47>, <  2.51,   0.14,  -7.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.87,   0.26,  -7.95>, <  2.51,   0.14,  -7.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.87,   0.26,  -7.95>, <  2.96,   0.59,  -8.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.05,   0.92,  -9.93>, <  2.96,   0.59,  -8.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.87,   0.26,  -7.95>, <  3.09,   1.39,  -7.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.30,   2.53,  -7.69>, <  3.09,   1.39,  -7.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.87,   0.26,  -7.95>, <  4.00,   1.06,  -6.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.13,   1.87,  -5.71>, <  4.00,   1.06,  -6.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.87,   0.26,  -7.95>, <  4.45,   1.51,  -8.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.02,   2.77,  -8.17>, <  4.45,   1.51,  -8.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.87,   0.26,  -7.95>, <  4.32,   0.71,  -9.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.77,   1.16, -10.41>, <  4.32,   0.71,  -9.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -8.83,  -0.03,  -8.00>, < -9.61,   1.11,  -7.87>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.92,   3.67, -10.63>, <  6.70,   2.54, -10.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -8.83,  -0.03,  -8.00>, <-10.19,  -0.15,  -7.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.77,   1.16, -10.41>, <  6.13,   1.28, -10.65>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -8.83,  -0.03,  -8.00>, < -8.38,   0.42,  -9.24>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.93,   0.87, -10.47>, < -8.38,   0.42,  -9.24>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -8.83,  -0.03,  -8.00>, < -9.74,   0.30,  -8.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.66,   2.06, -12.87>, <  6.58,   1.73, -11.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -8.83,  -0.03,  -8.00>, < -7.92,  -0.36,  -7.01>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.01,  -0.69,  -6.02>, < -7.92,  -0.36,  -7.01>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -8.83,  -0.03,  -8.00>, < -8.05,  -1.17,  -8.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.26,  -2.30,  -8.27>, < -8.05,  -1.17,  -8.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -8.83,  -0.03,  -8.00>, < -7.47,   0.09,  -8.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.11,   0.21,  -8.49>, < -7.47,   0.09,  -8.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -8.83,  -0.03,  -8.00>, < -8.70,   0.78,  -6.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -8.57,   1.58,  -5.76>, < -8.70,   0.78,  -6.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -8.83,  -0.03,  -8.00>, < -8.25,   1.23,  -8.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.68,   2.48,  -8.22>, < -8.25,   1.23,  -8.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.11,   0.21,  -8.49>, < -4.75,   0.33,  -8.73>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.39,   0.45,  -8.97>, < -4.75,   0.33,  -8.73>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.11,   0.21,  -8.49>, < -5.98,   1.01,  -7.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.85,   1.82,  -6.24>, < -5.98,   1.01,  -7.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.11,   0.21,  -8.49>, < -6.89,   1.35,  -8.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.68,   2.48,  -8.22>, < -6.89,   1.35,  -8.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.11,   0.21,  -8.49>, < -5.66,   0.66,  -9.72>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.21,   1.11, -10.95>, < -5.66,   0.66,  -9.72>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.11,   0.21,  -8.49>, < -5.53,   1.46,  -8.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.96,   2.72,  -8.70>, < -5.53,   1.46,  -8.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.39,   0.45,  -8.97>, < -2.03,   0.57,  -9.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.67,   0.68,  -9.45>, < -2.03,   0.57,  -9.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.39,   0.45,  -8.97>, < -3.26,   1.25,  -7.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.13,   2.05,  -6.72>, < -3.26,   1.25,  -7.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.39,   0.45,  -8.97>, < -2.81,   1.70,  -9.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.24,   2.96,  -9.19>, < -2.81,   1.70,  -9.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.39,   0.45,  -8.97>, < -4.30,   0.78,  -9.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.21,   1.11, -10.95>, < -4.30,   0.78,  -9.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.39,   0.45,  -8.97>, < -4.17,   1.58,  -8.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.96,   2.72,  -8.70>, < -4.17,   1.58,  -8.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.39,   0.45,  -8.97>, < -2.94,   0.90, -10.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.49,   1.35, -11.43>, < -2.94,   0.90, -10.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.67,   0.68,  -9.45>, < -0.54,   1.49,  -8.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.42,   2.29,  -7.21>, < -0.54,   1.49,  -8.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.67,   0.68,  -9.45>, < -1.45,   1.82,  -9.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.24,   2.96,  -9.19>, < -1.45,   1.82,  -9.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.67,   0.68,  -9.45>, < -1.58,   1.02, -10.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.49,   1.35, -11.43>, < -1.58,   1.02, -10.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.67,   0.68,  -9.45>, < -0.09,   1.94,  -9.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.48,   3.20,  -9.67>, < -0.09,   1.94,  -9.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.67,   0.68,  -9.45>, <  0.69,   0.80,  -9.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.05,   0.92,  -9.93>, <  0.69,   0.80,  -9.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.67,   0.68,  -9.45>, < -0.22,   1.14, -10.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.23,   1.59, -11.91>, < -0.22,   1.14, -10.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.05,   0.92,  -9.93>, <  1.26,   2.06,  -9.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.48,   3.20,  -9.67>, <  1.26,   2.06,  -9.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.05,   0.92,  -9.93>, <  2.18,   1.73,  -8.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.30,   2.53,  -7.69>, <  2.18,   1.73,  -8.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.05,   0.92,  -9.93>, <  2.62,   2.18, -10.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.20,   3.43, -10.15>, <  2.62,   2.18, -10.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.05,   0.92,  -9.93>, <  3.41,   1.04, -10.17>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.77,   1.16, -10.41>, <  3.41,   1.04, -10.17>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.05,   0.92,  -9.93>, <  2.50,   1.37, -11.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.95,   1.83, -12.39>, <  2.50,   1.37, -11.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.05,   0.92,  -9.93>, <  1.14,   1.26, -10.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.23,   1.59, -11.91>, <  1.14,   1.26, -10.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.77,   1.16, -10.41>, <  3.98,   2.30, -10.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.20,   3.43, -10.15>, <  3.98,   2.30, -10.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.77,   1.16, -10.41>, <  4.90,   1.96,  -9.29>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.02,   2.77,  -8.17>, <  4.90,   1.96,  -9.29>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.77,   1.16, -10.41>, <  5.34,   2.42, -10.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.92,   3.67, -10.63>, <  5.34,   2.42, -10.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.77,   1.16, -10.41>, <  3.86,   1.49, -11.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.95,   1.83, -12.39>, <  3.86,   1.49, -11.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.77,   1.16, -10.41>, <  5.22,   1.61, -11.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.66,   2.06, -12.87>, <  5.22,   1.61, -11.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.93,   0.87, -10.47>, < -7.48,   1.33, -11.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.03,   1.78, -12.93>, < -7.48,   1.33, -11.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.93,   0.87, -10.47>, < -9.29,   0.75, -10.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.66,   2.06, -12.87>, <  7.02,   2.18, -13.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.93,   0.87, -10.47>, < -8.84,   1.21, -11.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.56,   2.97, -15.34>, <  7.47,   2.63, -14.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.93,   0.87, -10.47>, < -8.71,   2.01, -10.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.82,   4.57, -13.09>, <  7.60,   3.44, -13.22>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.93,   0.87, -10.47>, < -7.15,  -0.26, -10.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.37,  -1.40, -10.73>, < -7.15,  -0.26, -10.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.93,   0.87, -10.47>, < -7.02,   0.54,  -9.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.11,   0.21,  -8.49>, < -7.02,   0.54,  -9.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.93,   0.87, -10.47>, < -7.80,   1.68,  -9.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.68,   2.48,  -8.22>, < -7.80,   1.68,  -9.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.93,   0.87, -10.47>, < -6.57,   0.99, -10.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.21,   1.11, -10.95>, < -6.57,   0.99, -10.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.93,   0.87, -10.47>, < -7.35,   2.13, -10.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.78,   3.38, -10.69>, < -7.35,   2.13, -10.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.21,   1.11, -10.95>, < -5.08,   1.92,  -9.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.96,   2.72,  -8.70>, < -5.08,   1.92,  -9.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.21,   1.11, -10.95>, < -3.85,   1.23, -11.19>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.49,   1.35, -11.43>, < -3.85,   1.23, -11.19>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.21,   1.11, -10.95>, < -6.00,   2.25, -10.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.78,   3.38, -10.69>, < -6.00,   2.25, -10.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.21,   1.11, -10.95>, < -4.76,   1.56, -12.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.31,   2.01, -13.41>, < -4.76,   1.56, -12.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.21,   1.11, -10.95>, < -4.64,   2.37, -11.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.06,   3.62, -11.17>, < -4.64,   2.37, -11.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.49,   1.35, -11.43>, < -2.37,   2.15, -10.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.24,   2.96,  -9.19>, < -2.37,   2.15, -10.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.49,   1.35, -11.43>, < -1.92,   2.61, -11.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.34,   3.86, -11.65>, < -1.92,   2.61, -11.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.49,   1.35, -11.43>, < -3.40,   1.68, -12.42>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.31,   2.01, -13.41>, < -3.40,   1.68, -12.42>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.49,   1.35, -11.43>, < -3.28,   2.49, -11.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.06,   3.62, -11.17>, < -3.28,   2.49, -11.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.49,   1.35, -11.43>, < -2.04,   1.80, -12.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.60,   2.25, -13.89>, < -2.04,   1.80, -12.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.49,   1.35, -11.43>, < -1.13,   1.47, -11.67>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.23,   1.59, -11.91>, < -1.13,   1.47, -11.67>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.23,   1.59, -11.91>, < -0.56,   2.72, -11.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.34,   3.86, -11.65>, < -0.56,   2.72, -11.78>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.23,   1.59, -11.91>, <  0.35,   2.39, -10.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.48,   3.20,  -9.67>, <  0.35,   2.39, -10.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.23,   1.59, -11.91>, < -0.68,   1.92, -12.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.60,   2.25, -13.89>, < -0.68,   1.92, -12.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.23,   1.59, -11.91>, <  0.80,   2.84, -12.02>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.38,   4.10, -12.13>, <  0.80,   2.84, -12.02>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.23,   1.59, -11.91>, <  0.67,   2.04, -13.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.12,   2.49, -14.37>, <  0.67,   2.04, -13.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.23,   1.59, -11.91>, <  1.59,   1.71, -12.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.95,   1.83, -12.39>, <  1.59,   1.71, -12.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.95,   1.83, -12.39>, <  3.07,   2.63, -11.27>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.20,   3.43, -10.15>, <  3.07,   2.63, -11.27>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.95,   1.83, -12.39>, <  3.39,   2.28, -13.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.84,   2.73, -14.85>, <  3.39,   2.28, -13.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.95,   1.83, -12.39>, <  2.16,   2.96, -12.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.38,   4.10, -12.13>, <  2.16,   2.96, -12.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.95,   1.83, -12.39>, <  2.03,   2.16, -13.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.12,   2.49, -14.37>, <  2.03,   2.16, -13.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.95,   1.83, -12.39>, <  3.52,   3.08, -12.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.10,   4.34, -12.61>, <  3.52,   3.08, -12.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.95,   1.83, -12.39>, <  4.31,   1.94, -12.63>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.66,   2.06, -12.87>, <  4.31,   1.94, -12.63>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.66,   2.06, -12.87>, <  5.79,   2.87, -11.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.92,   3.67, -10.63>, <  5.79,   2.87, -11.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.66,   2.06, -12.87>, <  4.75,   2.40, -13.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.84,   2.73, -14.85>, <  4.75,   2.40, -13.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.66,   2.06, -12.87>, <  4.88,   3.20, -12.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.10,   4.34, -12.61>, <  4.88,   3.20, -12.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.66,   2.06, -12.87>, <  6.11,   2.51, -14.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.56,   2.97, -15.34>, <  6.11,   2.51, -14.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.66,   2.06, -12.87>, <  6.24,   3.32, -12.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.82,   4.57, -13.09>, <  6.24,   3.32, -12.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.03,   1.78, -12.93>, < -6.59,   2.23, -14.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.14,   2.68, -15.39>, < -6.59,   2.23, -14.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.03,   1.78, -12.93>, < -7.94,   2.11, -13.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  7.46,   3.87, -17.80>, <  8.37,   3.54, -16.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.03,   1.78, -12.93>, < -8.39,   1.66, -12.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.56,   2.97, -15.34>, <  7.92,   3.09, -15.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.03,   1.78, -12.93>, < -7.82,   2.91, -12.80>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  7.72,   5.48, -15.55>, <  8.50,   4.34, -15.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.03,   1.78, -12.93>, < -6.46,   3.03, -13.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.88,   4.29, -13.15>, < -6.46,   3.03, -13.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.03,   1.78, -12.93>, < -6.25,   0.64, -13.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.47,  -0.50, -13.19>, < -6.25,   0.64, -13.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -7.03,   1.78, -12.93>, < -6.12,   1.44, -11.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.21,   1.11, -10.95>, < -6.12,   1.44, -11.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.03,   1.78, -12.93>, < -6.91,   2.58, -11.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.78,   3.38, -10.69>, < -6.91,   2.58, -11.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.03,   1.78, -12.93>, < -5.67,   1.90, -13.17>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.31,   2.01, -13.41>, < -5.67,   1.90, -13.17>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.31,   2.01, -13.41>, < -3.87,   2.47, -14.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.42,   2.92, -15.87>, < -3.87,   2.47, -14.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.31,   2.01, -13.41>, < -3.74,   3.27, -13.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.16,   4.53, -13.63>, < -3.74,   3.27, -13.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.31,   2.01, -13.41>, < -4.19,   2.82, -12.29>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.06,   3.62, -11.17>, < -4.19,   2.82, -12.29>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.31,   2.01, -13.41>, < -2.96,   2.13, -13.65>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.60,   2.25, -13.89>, < -2.96,   2.13, -13.65>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.60,   2.25, -13.89>, < -1.47,   3.06, -12.77>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.34,   3.86, -11.65>, < -1.47,   3.06, -12.77>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.60,   2.25, -13.89>, < -2.51,   2.58, -14.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.42,   2.92, -15.87>, < -2.51,   2.58, -14.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.60,   2.25, -13.89>, < -2.38,   3.39, -13.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.16,   4.53, -13.63>, < -2.38,   3.39, -13.76>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.60,   2.25, -13.89>, < -0.24,   2.37, -14.13>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.12,   2.49, -14.37>, < -0.24,   2.37, -14.13>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.60,   2.25, -13.89>, < -1.15,   2.70, -15.12>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.70,   3.16, -16.35>, < -1.15,   2.70, -15.12>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -1.60,   2.25, -13.89>, < -1.02,   3.51, -14.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.44,   4.76, -14.11>, < -1.02,   3.51, -14.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.12,   2.49, -14.37>, <  2.48,   2.61, -14.61>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.84,   2.73, -14.85>, <  2.48,   2.61, -14.61>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.12,   2.49, -14.37>, <  1.57,   2.94, -15.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.02,   3.39, -16.83>, <  1.57,   2.94, -15.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.12,   2.49, -14.37>, <  1.70,   3.75, -14.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.28,   5.00, -14.59>, <  1.70,   3.75, -14.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.12,   2.49, -14.37>, <  1.25,   3.29, -13.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.38,   4.10, -12.13>, <  1.25,   3.29, -13.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.12,   2.49, -14.37>, <  0.21,   2.82, -15.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.70,   3.16, -16.35>, <  0.21,   2.82, -15.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.12,   2.49, -14.37>, <  0.34,   3.63, -14.24>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.44,   4.76, -14.11>, <  0.34,   3.63, -14.24>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.84,   2.73, -14.85>, <  2.93,   3.06, -15.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.02,   3.39, -16.83>, <  2.93,   3.06, -15.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.84,   2.73, -14.85>, <  3.06,   3.86, -14.72>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.28,   5.00, -14.59>, <  3.06,   3.86, -14.72>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.84,   2.73, -14.85>, <  3.97,   3.53, -13.73>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.10,   4.34, -12.61>, <  3.97,   3.53, -13.73>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.84,   2.73, -14.85>, <  5.20,   2.85, -15.09>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.56,   2.97, -15.34>, <  5.20,   2.85, -15.09>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.84,   2.73, -14.85>, <  4.29,   3.18, -16.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.74,   3.63, -17.32>, <  4.29,   3.18, -16.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.84,   2.73, -14.85>, <  4.42,   3.98, -14.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.00,   5.24, -15.07>, <  4.42,   3.98, -14.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  6.56,   2.97, -15.34>, <  7.01,   3.42, -16.57>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  7.46,   3.87, -17.80>, <  7.01,   3.42, -16.57>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.56,   2.97, -15.34>, <  7.14,   4.22, -15.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  7.72,   5.48, -15.55>, <  7.14,   4.22, -15.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  6.56,   2.97, -15.34>, <  6.69,   3.77, -14.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.82,   4.57, -13.09>, <  6.69,   3.77, -14.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  6.56,   2.97, -15.34>, <  5.65,   3.30, -16.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.74,   3.63, -17.32>, <  5.65,   3.30, -16.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  6.56,   2.97, -15.34>, <  5.78,   4.10, -15.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.00,   5.24, -15.07>, <  5.78,   4.10, -15.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.14,   2.68, -15.39>, < -7.50,   2.56, -15.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  7.46,   3.87, -17.80>, <  8.82,   3.99, -18.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.14,   2.68, -15.39>, < -6.01,   3.48, -14.27>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.88,   4.29, -13.15>, < -6.01,   3.48, -14.27>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.14,   2.68, -15.39>, < -7.05,   3.01, -16.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.97,  -0.64,  -5.49>, <  3.88,  -0.98,  -4.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.14,   2.68, -15.39>, < -6.92,   3.82, -15.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.23,   0.96,  -3.24>, <  4.01,  -0.17,  -3.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.14,   2.68, -15.39>, < -5.69,   3.13, -16.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<-10.63,  -1.83,  -3.08>, <-11.07,  -2.29,  -1.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.14,   2.68, -15.39>, < -6.26,   1.88, -16.51>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.54,  -2.92,  -5.75>, <  4.66,  -2.11,  -4.63>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.14,   2.68, -15.39>, < -5.35,   1.54, -15.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.57,   0.41, -15.65>, < -5.35,   1.54, -15.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -6.14,   2.68, -15.39>, < -5.23,   2.35, -14.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.31,   2.01, -13.41>, < -5.23,   2.35, -14.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.14,   2.68, -15.39>, < -4.78,   2.80, -15.63>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.42,   2.92, -15.87>, < -4.78,   2.80, -15.63>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.14,   2.68, -15.39>, < -5.56,   3.93, -15.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<-10.37,  -0.23,  -0.84>, <-10.95,  -1.48,  -0.73>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.42,   2.92, -15.87>, < -3.29,   3.72, -14.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.16,   4.53, -13.63>, < -3.29,   3.72, -14.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.42,   2.92, -15.87>, < -2.06,   3.04, -16.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.70,   3.16, -16.35>, < -2.06,   3.04, -16.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.42,   2.92, -15.87>, < -3.55,   2.11, -16.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -9.06,  -4.11,  -3.34>, < -8.93,  -3.30,  -2.22>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -3.42,   2.92, -15.87>, < -2.97,   3.37, -17.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.91,  -1.60,  -3.56>, < -8.36,  -2.05,  -2.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.42,   2.92, -15.87>, < -4.20,   4.05, -15.74>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<-10.37,  -0.23,  -0.84>, < -9.59,  -1.36,  -0.97>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.42,   2.92, -15.87>, < -2.84,   4.17, -15.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.65,   0.01,  -1.32>, < -8.23,  -1.24,  -1.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.70,   3.16, -16.35>, <  0.66,   3.27, -16.59>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.02,   3.39, -16.83>, <  0.66,   3.27, -16.59>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.70,   3.16, -16.35>, < -0.57,   3.96, -15.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.44,   4.76, -14.11>, < -0.57,   3.96, -15.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.70,   3.16, -16.35>, < -0.83,   2.35, -17.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -6.34,  -3.87,  -3.82>, < -6.21,  -3.07,  -2.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {< -0.70,   3.16, -16.35>, < -1.61,   3.49, -17.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.91,  -1.60,  -3.56>, < -7.00,  -1.93,  -2.57>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.70,   3.16, -16.35>, < -1.48,   4.29, -16.22>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -7.65,   0.01,  -1.32>, < -6.87,  -1.12,  -1.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.70,   3.16, -16.35>, < -0.25,   3.61, -17.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.19,  -1.36,  -4.04>, < -5.64,  -1.81,  -2.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.70,   3.16, -16.35>, < -0.12,   4.41, -16.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.93,   0.25,  -1.80>, < -5.51,  -1.01,  -1.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.02,   3.39, -16.83>, <  2.15,   4.20, -15.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.28,   5.00, -14.59>, <  2.15,   4.20, -15.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.02,   3.39, -16.83>, <  3.38,   3.51, -17.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.74,   3.63, -17.32>, <  3.38,   3.51, -17.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.02,   3.39, -16.83>, <  1.89,   2.59, -17.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -3.62,  -3.63,  -4.31>, < -3.49,  -2.83,  -3.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  2.02,   3.39, -16.83>, <  1.11,   3.73, -17.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.19,  -1.36,  -4.04>, < -4.28,  -1.69,  -3.05>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.02,   3.39, -16.83>, <  2.47,   3.84, -18.07>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.47,  -1.12,  -4.52>, < -2.92,  -1.57,  -3.29>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.02,   3.39, -16.83>, <  1.24,   4.53, -16.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -4.93,   0.25,  -1.80>, < -4.15,  -0.89,  -1.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.02,   3.39, -16.83>, <  2.60,   4.65, -16.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.21,   0.49,  -2.28>, < -2.79,  -0.77,  -2.17>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.74,   3.63, -17.32>, <  6.10,   3.75, -17.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  7.46,   3.87, -17.80>, <  6.10,   3.75, -17.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.74,   3.63, -17.32>, <  4.87,   4.43, -16.19>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  5.00,   5.24, -15.07>, <  4.87,   4.43, -16.19>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.74,   3.63, -17.32>, <  4.61,   2.83, -18.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -0.90,  -3.39,  -4.79>, < -0.77,  -2.59,  -3.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  4.74,   3.63, -17.32>, <  5.32,   4.89, -17.43>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.51,   0.73,  -2.76>, < -0.07,  -0.53,  -2.65>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.74,   3.63, -17.32>, <  3.83,   3.96, -18.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.47,  -1.12,  -4.52>, < -1.56,  -1.45,  -3.53>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  4.74,   3.63, -17.32>, <  3.96,   4.77, -17.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -2.21,   0.49,  -2.28>, < -1.43,  -0.65,  -2.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.74,   3.63, -17.32>, <  5.19,   4.08, -18.55>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.25,  -0.88,  -5.01>, < -0.20,  -1.33,  -3.77>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  7.46,   3.87, -17.80>, <  7.59,   4.67, -16.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  7.72,   5.48, -15.55>, <  7.59,   4.67, -16.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  7.46,   3.87, -17.80>, <  6.68,   5.01, -17.67>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.51,   0.73,  -2.76>, <  1.29,  -0.41,  -2.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  7.46,   3.87, -17.80>, <  6.55,   4.20, -18.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  0.25,  -0.88,  -5.01>, <  1.16,  -1.21,  -4.02>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  7.46,   3.87, -17.80>, <  7.33,   3.07, -18.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  1.82,  -3.16,  -5.27>, <  1.94,  -2.35,  -4.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{vmd}}}
cylinder {<  7.46,   3.87, -17.80>, <  7.91,   4.32, -19.03>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  2.97,  -0.64,  -5.49>, <  2.52,  -1.10,  -4.26>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  7.46,   3.87, -17.80>, <  8.04,   5.12, -17.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {<  3.23,   0.96,  -3.24>, <  2.65,  -0.29,  -3.13>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<-10.37,  -0.23,  -0.84>, < -9.01,  -0.11,  -1.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.65,   0.01,  -1.32>, < -9.01,  -0.11,  -1.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<-10.37,  -0.23,  -0.84>, < -9.92,   0.22,  -2.07>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -9.47,   0.68,  -3.30>, < -9.92,   0.22,  -2.07>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<-10.37,  -0.23,  -0.84>, < -9.90,   0.69,  -0.61>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -9.43,   1.60,  -0.39>, < -9.90,   0.69,  -0.61>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {< -7.65,   0.01,  -1.32>, < -7.20,   0.46,  -2.55>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.75,   0.91,  -3.78>, < -7.20,   0.46,  -2.55>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.65,   0.01,  -1.32>, < -8.56,   0.34,  -2.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -9.47,   0.68,  -3.30>, < -8.56,   0.34,  -2.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.65,   0.01,  -1.32>, < -8.54,   0.81,  -0.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -9.43,   1.60,  -0.39>, < -8.54,   0.81,  -0.85>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {< -7.65,   0.01,  -1.32>, < -6.29,   0.13,  -1.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.93,   0.25,  -1.80>, < -6.29,   0.13,  -1.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.93,   0.25,  -1.80>, < -5.84,   0.58,  -2.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.75,   0.91,  -3.78>, < -5.84,   0.58,  -2.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.93,   0.25,  -1.80>, < -4.48,   0.70,  -3.03>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.03,   1.15,  -4.26>, < -4.48,   0.70,  -3.03>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.93,   0.25,  -1.80>, < -3.57,   0.37,  -2.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.21,   0.49,  -2.28>, < -3.57,   0.37,  -2.04>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.21,   0.49,  -2.28>, < -3.12,   0.82,  -3.27>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.03,   1.15,  -4.26>, < -3.12,   0.82,  -3.27>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.21,   0.49,  -2.28>, < -0.85,   0.61,  -2.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.51,   0.73,  -2.76>, < -0.85,   0.61,  -2.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.21,   0.49,  -2.28>, < -1.76,   0.94,  -3.51>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.31,   1.39,  -4.74>, < -1.76,   0.94,  -3.51>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.51,   0.73,  -2.76>, < -0.40,   1.06,  -3.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.31,   1.39,  -4.74>, < -0.40,   1.06,  -3.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.51,   0.73,  -2.76>, <  0.96,   1.18,  -3.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.41,   1.63,  -5.22>, <  0.96,   1.18,  -3.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.51,   0.73,  -2.76>, <  1.87,   0.84,  -3.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.23,   0.96,  -3.24>, <  1.87,   0.84,  -3.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.23,   0.96,  -3.24>, <  2.32,   1.30,  -4.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.41,   1.63,  -5.22>, <  2.32,   1.30,  -4.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.23,   0.96,  -3.24>, <  3.01,   1.82,  -2.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.80,   2.67,  -2.55>, <  3.01,   1.82,  -2.90>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {<  3.23,   0.96,  -3.24>, <  3.68,   1.41,  -4.47>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.13,   1.87,  -5.71>, <  3.68,   1.41,  -4.47>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.23,   0.96,  -3.24>, <  4.59,   1.08,  -3.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<-10.37,  -0.23,  -0.84>, <-11.73,  -0.35,  -0.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -9.47,   0.68,  -3.30>, < -8.11,   0.80,  -3.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.75,   0.91,  -3.78>, < -8.11,   0.80,  -3.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -9.47,   0.68,  -3.30>, < -9.02,   1.13,  -4.53>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -8.57,   1.58,  -5.76>, < -9.02,   1.13,  -4.53>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.75,   0.91,  -3.78>, < -6.40,   2.02,  -4.11>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.05,   3.13,  -4.44>, < -6.40,   2.02,  -4.11>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {< -6.75,   0.91,  -3.78>, < -5.39,   1.03,  -4.02>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.03,   1.15,  -4.26>, < -5.39,   1.03,  -4.02>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.75,   0.91,  -3.78>, < -7.66,   1.25,  -4.77>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -8.57,   1.58,  -5.76>, < -7.66,   1.25,  -4.77>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.75,   0.91,  -3.78>, < -6.30,   1.37,  -5.01>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.85,   1.82,  -6.24>, < -6.30,   1.37,  -5.01>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.03,   1.15,  -4.26>, < -5.04,   2.14,  -4.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.05,   3.13,  -4.44>, < -5.04,   2.14,  -4.35>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {< -4.03,   1.15,  -4.26>, < -2.67,   1.27,  -4.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.31,   1.39,  -4.74>, < -2.67,   1.27,  -4.50>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.03,   1.15,  -4.26>, < -4.94,   1.48,  -5.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.85,   1.82,  -6.24>, < -4.94,   1.48,  -5.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.03,   1.15,  -4.26>, < -3.58,   1.60,  -5.49>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.13,   2.05,  -6.72>, < -3.58,   1.60,  -5.49>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.31,   1.39,  -4.74>, < -2.22,   1.72,  -5.73>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.13,   2.05,  -6.72>, < -2.22,   1.72,  -5.73>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.31,   1.39,  -4.74>, < -0.86,   1.84,  -5.97>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.42,   2.29,  -7.21>, < -0.86,   1.84,  -5.97>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.31,   1.39,  -4.74>, <  0.05,   1.51,  -4.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.41,   1.63,  -5.22>, <  0.05,   1.51,  -4.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.41,   1.63,  -5.22>, <  0.50,   1.96,  -6.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.42,   2.29,  -7.21>, <  0.50,   1.96,  -6.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.41,   1.63,  -5.22>, <  1.85,   2.08,  -6.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.30,   2.53,  -7.69>, <  1.85,   2.08,  -6.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.41,   1.63,  -5.22>, <  2.77,   1.75,  -5.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.13,   1.87,  -5.71>, <  2.77,   1.75,  -5.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.13,   1.87,  -5.71>, <  3.21,   2.20,  -6.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.30,   2.53,  -7.69>, <  3.21,   2.20,  -6.70>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.13,   1.87,  -5.71>, <  4.57,   2.32,  -6.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.02,   2.77,  -8.17>, <  4.57,   2.32,  -6.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.13,   1.87,  -5.71>, <  5.04,   1.53,  -4.72>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<-10.37,  -0.23,  -0.84>, <-11.28,   0.11,  -1.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.13,   1.87,  -5.71>, <  5.49,   1.98,  -5.95>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -9.47,   0.68,  -3.30>, <-10.83,   0.56,  -3.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -8.57,   1.58,  -5.76>, < -7.21,   1.70,  -6.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.85,   1.82,  -6.24>, < -7.21,   1.70,  -6.00>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -8.57,   1.58,  -5.76>, < -8.12,   2.03,  -6.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.68,   2.48,  -8.22>, < -8.12,   2.03,  -6.99>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.85,   1.82,  -6.24>, < -5.95,   2.47,  -5.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.05,   3.13,  -4.44>, < -5.95,   2.47,  -5.34>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {< -5.85,   1.82,  -6.24>, < -4.49,   1.94,  -6.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.13,   2.05,  -6.72>, < -4.49,   1.94,  -6.48>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.85,   1.82,  -6.24>, < -6.76,   2.15,  -7.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.68,   2.48,  -8.22>, < -6.76,   2.15,  -7.23>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.85,   1.82,  -6.24>, < -5.41,   2.27,  -7.47>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.96,   2.72,  -8.70>, < -5.41,   2.27,  -7.47>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.13,   2.05,  -6.72>, < -1.78,   2.17,  -6.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.42,   2.29,  -7.21>, < -1.78,   2.17,  -6.96>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.13,   2.05,  -6.72>, < -2.69,   2.51,  -7.95>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.24,   2.96,  -9.19>, < -2.69,   2.51,  -7.95>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.13,   2.05,  -6.72>, < -4.05,   2.39,  -7.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.96,   2.72,  -8.70>, < -4.05,   2.39,  -7.71>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.42,   2.29,  -7.21>, < -1.33,   2.63,  -8.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.24,   2.96,  -9.19>, < -1.33,   2.63,  -8.20>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.42,   2.29,  -7.21>, <  0.03,   2.74,  -8.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.48,   3.20,  -9.67>, <  0.03,   2.74,  -8.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.42,   2.29,  -7.21>, <  0.94,   2.41,  -7.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.30,   2.53,  -7.69>, <  0.94,   2.41,  -7.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.30,   2.53,  -7.69>, <  1.39,   2.86,  -8.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.48,   3.20,  -9.67>, <  1.39,   2.86,  -8.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.30,   2.53,  -7.69>, <  2.75,   2.98,  -8.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.20,   3.43, -10.15>, <  2.75,   2.98,  -8.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.30,   2.53,  -7.69>, <  3.66,   2.65,  -7.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.02,   2.77,  -8.17>, <  3.66,   2.65,  -7.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.02,   2.77,  -8.17>, <  4.11,   3.10,  -9.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.20,   3.43, -10.15>, <  4.11,   3.10,  -9.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.02,   2.77,  -8.17>, <  5.47,   3.22,  -9.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.92,   3.67, -10.63>, <  5.47,   3.22,  -9.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.02,   2.77,  -8.17>, <  5.93,   2.44,  -7.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -9.47,   0.68,  -3.30>, <-10.38,   1.01,  -4.29>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.02,   2.77,  -8.17>, <  6.38,   2.89,  -8.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -8.57,   1.58,  -5.76>, < -9.93,   1.46,  -5.52>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.68,   2.48,  -8.22>, < -6.32,   2.60,  -8.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.96,   2.72,  -8.70>, < -6.32,   2.60,  -8.46>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.68,   2.48,  -8.22>, < -7.23,   2.93,  -9.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.78,   3.38, -10.69>, < -7.23,   2.93,  -9.45>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.96,   2.72,  -8.70>, < -3.60,   2.84,  -8.95>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.24,   2.96,  -9.19>, < -3.60,   2.84,  -8.95>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.96,   2.72,  -8.70>, < -5.87,   3.05,  -9.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.78,   3.38, -10.69>, < -5.87,   3.05,  -9.69>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.96,   2.72,  -8.70>, < -4.51,   3.17,  -9.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.06,   3.62, -11.17>, < -4.51,   3.17,  -9.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.24,   2.96,  -9.19>, < -2.45,   3.81,  -8.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.66,   4.66,  -8.49>, < -2.45,   3.81,  -8.84>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {< -2.24,   2.96,  -9.19>, < -1.79,   3.41, -10.42>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.34,   3.86, -11.65>, < -1.79,   3.41, -10.42>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.24,   2.96,  -9.19>, < -3.15,   3.29, -10.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.06,   3.62, -11.17>, < -3.15,   3.29, -10.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.24,   2.96,  -9.19>, < -0.88,   3.08,  -9.43>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.48,   3.20,  -9.67>, < -0.88,   3.08,  -9.43>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.48,   3.20,  -9.67>, < -0.43,   3.53, -10.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.34,   3.86, -11.65>, < -0.43,   3.53, -10.66>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.48,   3.20,  -9.67>, <  1.84,   3.31,  -9.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.20,   3.43, -10.15>, <  1.84,   3.31,  -9.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.48,   3.20,  -9.67>, <  0.93,   3.65, -10.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.38,   4.10, -12.13>, <  0.93,   3.65, -10.90>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.20,   3.43, -10.15>, <  4.56,   3.55, -10.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.92,   3.67, -10.63>, <  4.56,   3.55, -10.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.20,   3.43, -10.15>, <  2.29,   3.77, -11.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.38,   4.10, -12.13>, <  2.29,   3.77, -11.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.20,   3.43, -10.15>, <  3.65,   3.88, -11.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.10,   4.34, -12.61>, <  3.65,   3.88, -11.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.92,   3.67, -10.63>, <  5.01,   4.00, -11.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.10,   4.34, -12.61>, <  5.01,   4.00, -11.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.92,   3.67, -10.63>, <  6.37,   4.12, -11.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  6.82,   4.57, -13.09>, <  6.37,   4.12, -11.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.92,   3.67, -10.63>, <  6.83,   3.34,  -9.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -8.57,   1.58,  -5.76>, < -9.48,   1.91,  -6.75>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.92,   3.67, -10.63>, <  7.28,   3.79, -10.87>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.68,   2.48,  -8.22>, < -9.04,   2.36,  -7.98>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.78,   3.38, -10.69>, < -5.42,   3.50, -10.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.06,   3.62, -11.17>, < -5.42,   3.50, -10.93>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.06,   3.62, -11.17>, < -2.70,   3.74, -11.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.34,   3.86, -11.65>, < -2.70,   3.74, -11.41>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.06,   3.62, -11.17>, < -3.61,   4.07, -12.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.16,   4.53, -13.63>, < -3.61,   4.07, -12.40>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.34,   3.86, -11.65>, < -2.25,   4.19, -12.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.16,   4.53, -13.63>, < -2.25,   4.19, -12.64>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.34,   3.86, -11.65>, <  0.02,   3.98, -11.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.38,   4.10, -12.13>, <  0.02,   3.98, -11.89>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -1.34,   3.86, -11.65>, < -0.89,   4.31, -12.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.44,   4.76, -14.11>, < -0.89,   4.31, -12.88>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.38,   4.10, -12.13>, <  1.83,   4.55, -13.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.28,   5.00, -14.59>, <  1.83,   4.55, -13.36>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.38,   4.10, -12.13>, <  2.74,   4.22, -12.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.10,   4.34, -12.61>, <  2.74,   4.22, -12.37>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  1.38,   4.10, -12.13>, <  0.47,   4.43, -13.12>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.44,   4.76, -14.11>, <  0.47,   4.43, -13.12>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.10,   4.34, -12.61>, <  3.19,   4.67, -13.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.28,   5.00, -14.59>, <  3.19,   4.67, -13.60>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.10,   4.34, -12.61>, <  5.46,   4.46, -12.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  6.82,   4.57, -13.09>, <  5.46,   4.46, -12.85>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.10,   4.34, -12.61>, <  4.55,   4.79, -13.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.00,   5.24, -15.07>, <  4.55,   4.79, -13.84>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  4.10,   4.34, -12.61>, <  4.45,   5.45, -12.94>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<-11.51,   5.13, -10.38>, <-11.86,   4.02, -10.05>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {<  6.82,   4.57, -13.09>, <  7.27,   5.03, -14.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  7.72,   5.48, -15.55>, <  7.27,   5.03, -14.32>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  6.82,   4.57, -13.09>, <  5.91,   4.91, -14.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.00,   5.24, -15.07>, <  5.91,   4.91, -14.08>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  6.82,   4.57, -13.09>, <  5.81,   5.56, -13.18>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<-11.51,   5.13, -10.38>, <-10.50,   4.14, -10.29>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {<  6.82,   4.57, -13.09>, <  7.73,   4.24, -12.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.68,   2.48,  -8.22>, < -8.59,   2.81,  -9.21>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  6.82,   4.57, -13.09>, <  8.18,   4.69, -13.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.78,   3.38, -10.69>, < -8.14,   3.27, -10.44>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.88,   4.29, -13.15>, < -7.24,   4.17, -12.91>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  7.72,   5.48, -15.55>, <  9.08,   5.60, -15.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.88,   4.29, -13.15>, < -6.79,   4.62, -14.14>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.23,   0.96,  -3.24>, <  4.14,   0.63,  -2.25>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.88,   4.29, -13.15>, < -6.33,   3.84, -11.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.78,   3.38, -10.69>, < -6.33,   3.84, -11.92>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.88,   4.29, -13.15>, < -5.10,   3.15, -13.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.31,   2.01, -13.41>, < -5.10,   3.15, -13.28>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.0} finish{jmol}}}
cylinder {< -5.88,   4.29, -13.15>, < -4.52,   4.41, -13.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.16,   4.53, -13.63>, < -4.52,   4.41, -13.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.88,   4.29, -13.15>, < -4.97,   3.95, -12.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.06,   3.62, -11.17>, < -4.97,   3.95, -12.16>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -5.88,   4.29, -13.15>, < -5.43,   4.74, -14.38>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<-10.37,  -0.23,  -0.84>, <-10.82,  -0.68,   0.39>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.16,   4.53, -13.63>, < -1.80,   4.64, -13.87>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.44,   4.76, -14.11>, < -1.80,   4.64, -13.87>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.16,   4.53, -13.63>, < -4.07,   4.86, -14.62>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<-10.37,  -0.23,  -0.84>, < -9.46,  -0.56,   0.15>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -3.16,   4.53, -13.63>, < -2.71,   4.98, -14.86>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.65,   0.01,  -1.32>, < -8.10,  -0.44,  -0.09>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.44,   4.76, -14.11>, <  0.92,   4.88, -14.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.28,   5.00, -14.59>, <  0.92,   4.88, -14.35>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.44,   4.76, -14.11>, < -1.35,   5.10, -15.10>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -7.65,   0.01,  -1.32>, < -6.74,  -0.32,  -0.33>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -0.44,   4.76, -14.11>, <  0.01,   5.21, -15.34>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.93,   0.25,  -1.80>, < -5.38,  -0.20,  -0.57>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.28,   5.00, -14.59>, <  3.64,   5.12, -14.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.00,   5.24, -15.07>, <  3.64,   5.12, -14.83>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.28,   5.00, -14.59>, <  1.37,   5.33, -15.58>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -4.93,   0.25,  -1.80>, < -4.02,  -0.08,  -0.81>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  2.28,   5.00, -14.59>, <  2.73,   5.45, -15.82>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.21,   0.49,  -2.28>, < -2.66,   0.04,  -1.05>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.00,   5.24, -15.07>, <  6.36,   5.36, -15.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  7.72,   5.48, -15.55>, <  6.36,   5.36, -15.31>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.00,   5.24, -15.07>, <  4.90,   5.90, -14.17>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<-11.51,   5.13, -10.38>, <-11.41,   4.47, -11.28>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {<  5.00,   5.24, -15.07>, <  5.45,   5.69, -16.30>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.51,   0.73,  -2.76>, <  0.06,   0.27,  -1.53>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  5.00,   5.24, -15.07>, <  4.09,   5.57, -16.06>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -2.21,   0.49,  -2.28>, < -1.30,   0.15,  -1.29>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  7.72,   5.48, -15.55>, <  6.81,   5.81, -16.54>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  0.51,   0.73,  -2.76>, <  1.42,   0.39,  -1.77>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  7.72,   5.48, -15.55>, <  8.17,   5.93, -16.79>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  3.23,   0.96,  -3.24>, <  2.78,   0.51,  -2.01>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {<  7.72,   5.48, -15.55>, <  8.63,   5.14, -14.56>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -6.78,   3.38, -10.69>, < -7.69,   3.72, -11.68>, Rbond texture{pigment {color rgb <0.82, 0.82, 0.88> transmit 0.4} finish{intermediate}}}
cylinder {< -9.43,   1.60,  -0.39>, < -9.44,   2.14,  -0.19>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {< -9.46,   2.68,   0.00>, < -9.44,   2.14,  -0.19>, Rbond texture{pigment {color rgb <1.00, 0.05, 0.05> transmit 0.0} finish{glass}}}
cylinder {< -6.05,   3.13,  -4.44>, < -6.06,   3.67,  -4.25>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {< -6.07,   4.22,  -4.05>, < -6.06,   3.67,  -4.25>, Rbond texture{pigment {color rgb <1.00, 0.05, 0.05> transmit 0.0} finish{glass}}}
cylinder {< -2.66,   4.66,  -8.49>, < -2.68,   5.21,  -8.30>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {< -2.69,   5.75,  -8.11>, < -2.68,   5.21,  -8.30>, Rbond texture{pigment {color rgb <1.00, 0.05, 0.05> transmit 0.0} finish{glass}}}
cylinder {<  2.80,   2.67,  -2.55>, <  2.79,   3.21,  -2.36>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {<  2.77,   3.75,  -2.16>, <  2.79,   3.21,  -2.36>, Rbond texture{pigment {color rgb <1.00, 0.05, 0.05> transmit 0.0} finish{glass}}}
cylinder {<-11.51,   5.13, -10.38>, <-11.52,   5.67, -10.19>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{simple}}}
cylinder {<-11.53,   6.21,  -9.99>, <-11.52,   5.67, -10.19>, Rbond texture{pigment {color rgb <1.00, 0.05, 0.05> transmit 0.0} finish{glass}}}
// no constraints
