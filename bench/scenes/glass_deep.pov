// bench: deep reflection and refraction — a ring of glass and mirror balls
// inside a mirrored box corner over a checker floor, max_trace_level 20, so
// most camera rays spawn long reflected/refracted chains.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 20 adc_bailout 0.001 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> angle 50 }
light_source { <-4, 8, -6>, rgb 1 }
light_source { <5, 6, -2>, rgb <0.4, 0.5, 0.7> }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.1 } finish { reflection 0.3 } }
plane { z, 6 pigment { rgb 0.2 } finish { reflection 0.9 } }
plane { x, -6 pigment { rgb 0.2 } finish { reflection 0.9 } }
plane { x, 6 pigment { rgb 0.2 } finish { reflection 0.9 } }
#declare I = 0;
#while (I < 12)
  #declare A = I * 30;
  sphere { <2.6 * cos(radians(A)), 0.7, 2.6 * sin(radians(A))>, 0.7
    #if (mod(I, 2) = 0)
      pigment { rgbf <0.95, 0.98, 1, 0.9> } finish { reflection 0.1 phong 0.8 } interior { ior 1.5 }
    #else
      pigment { rgb <0.8, 0.7, 0.5> } finish { reflection 0.85 specular 0.6 roughness 0.01 }
    #end
  }
  #declare I = I + 1;
#end
sphere { <0, 1.2, 0>, 1.2 pigment { rgbf <1, 1, 1, 0.95> } finish { reflection 0.05 } interior { ior 1.33 } }
