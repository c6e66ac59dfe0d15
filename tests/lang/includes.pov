// lang test: POV-Ray's include files; values and macros compared with povray.
#version 3.7;
#include "colors.inc"
#include "consts.inc"
#include "math.inc"
#include "transforms.inc"
#include "rand.inc"
#include "strings.inc"
#include "arrays.inc"
#include "finish.inc"
#include "metals.inc"
#include "golds.inc"
#include "glass.inc"
#debug concat(vstr(5, Orange, ",", 0, 4), " ", vstr(5, NeonPink, ",", 0, 4), "\n")
#debug concat(str(even(4), 0, 0), str(odd(4), 0, 0), str(Interpolate(0.5, 0, 1, 10, 20, 1), 0, 4), " ",
              str(Mean(array[3] {1, 2, 6}), 0, 4), " ", str(sind(30), 0, 6), " ", str(max3(1, 5, 3), 0, 0),
              str(min3(4, 2, 3), 0, 0), " ", str(atan2d(1, 1), 0, 4), " ", str(clip(5, 0, 2), 0, 1), str(clamp(5, 0, 2), 0, 1), "\n")
#debug concat(vstr(3, VPerp_To_Vector(<1, 2, 3>), ",", 0, 6), " ", vstr(3, VProject_Axis(<1, 2, 3>, y), ",", 0, 6), "\n")
#debug concat(str(VAngleD(x, y), 0, 4), " ", str(f_sqr(3), 0, 0), " ", str(sgn(-2), 0, 0), "\n")
#declare RS = seed(7);
#debug concat(str(SRand(RS), 0, 8), " ", str(RRand(2, 5, RS), 0, 8), " ", str(Rand_Normal(0, 1, RS), 0, 8), "\n")
#debug concat(str(Rand_Gamma(2, 1, RS), 0, 8), " ", vstr(3, VRand(RS), ",", 0, 8), "\n")
#debug concat(vstr(3, VRand_In_Sphere(RS), ",", 0, 8), "\n")
#debug concat(Str(12.5), "|", VStr(<1, 2, 3>), "|", CRGBStr(Red, 0, 2), "\n")
#declare Arr = array[5] {5, 3, 9, 1, 7};
Sort_Array(Arr)
#debug concat(str(Arr[0], 0, 0), str(Arr[1], 0, 0), str(Arr[2], 0, 0), str(Arr[3], 0, 0), str(Arr[4], 0, 0), "\n")
#declare Cc = CH2RGB(120);
#debug concat(vstr(3, Cc, ",", 0, 6), " ", vstr(3, CHSV2RGB(<200, 0.5, 0.8>), ",", 0, 6), "\n")
#debug concat(vstr(3, CRGB2HSV(<0.2, 0.4, 0.9>), ",", 0, 6), "\n")
#declare Tr = Reorient_Trans(x, y);
#declare Ob = sphere { <1, 2, 3>, 1 transform { Tr } }
#declare Tr2 = transform { Axis_Rotate_Trans(<1, 1, 0>, 30) }
