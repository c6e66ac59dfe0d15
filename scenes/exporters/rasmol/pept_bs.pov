// File: pept_bs.pov
// Creator: RasMol Version 2.7.6.0
// Version: POV-Ray Version 3
// Needs objectfile "pept_bs.inc"

// Original image size: H = 576, W = 576

// OrigCX = 466, OrigCY = -2434, OrigCZ = -5027, Scale = 0.0788393

// Camera
camera {
    orthographic
    location <0.146956, -1.45739, -40>
    look_at <0.146956, -1.45739, 0.989121>
    up <0, -2.304, 0>
    right <2.304, 0, 0>
}

// Light
light_source {<20000, -20000, -40000> color rgb <1.0, 1.0, 1.0>}

background { color rgb <0, 0, 0> }

union {   
// Objects
   // union finish
   // change "T" to a higher value (up to 1.0, e.g. 0.8) and
   // uncomment "hollow" to make your object transparent
   #declare F = finish { specular 0.4 roughness 0.005
                         diffuse 0.8
                         ambient 0.2 }
   #declare T = 0
   #include "pept_bs.inc"
   // no_shadow
   // hollow
   matrix 
        < 0.0788393,	0,	-0,
          0,	0.0682768,	0.0394197,
          -0,	-0.0394197,	0.0682768,
          0,	0,	0 >
}
