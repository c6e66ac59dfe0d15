// File: pept_spacefill.pov
// Creator: RasMol Version 2.7.6.0
// Version: POV-Ray Version 2.2

#include "shapes.inc"
#include "colors.inc"
#include "textures.inc"

// Camera
camera {    location <0, 0, -13.592>
    look_at <0, 0, 0>
}

// Light
light_source {<0, 20, -100> color rgb <1, 1, 1>}

// Objects
object {sphere {<3.004, -8.073, 5.08> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<2.12, -6.987, 5.59> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<2.769, -6.284, 6.78> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<4.152, -5.732, 6.459> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<4.476, -4.631, 6.95> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<4.923, -6.395, 5.728> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<1.925, -6.017, 4.438> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<2.592, -6.153, 3.409> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<1.044, -5.035, 4.603> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<0.774, -4.089, 3.525> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-0.666, -4.26, 3.024> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-1.139, -5.945, 2.53> 1.848}
  texture {
    pigment {color rgb <1, 0.784314, 0.196078>}
  }
}
object {sphere {<0.978, -2.63, 3.904> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<1.161, -2.303, 5.08> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<0.928, -1.768, 2.888> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<1.059, -0.32, 3.043> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<2.362, 0.17, 2.444> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-0.128, 0.318, 2.328> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-0.532, -0.131, 1.254> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<-0.691, 1.359, 2.93> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<-1.857, 2.021, 2.363> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-3.097, 1.744, 3.236> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-3.364, 0.278, 3.528> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-2.695, -0.528, 4.42> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-4.371, -0.549, 2.929> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-4.254, -1.84, 3.502> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-5.364, -0.323, 1.961> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-3.224, -1.799, 4.406> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<-5.092, -2.902, 3.141> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-6.202, -1.384, 1.598> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-6.058, -2.654, 2.189> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-1.633, 3.524, 2.264> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-1.112, 4.144, 3.189> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<-1.999, 4.102, 1.127> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<-1.87, 5.531, 0.935> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-1.073, 5.865, -0.325> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-0.925, 7.34, -0.559> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-1.282, 8.117, -1.609> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-0.394, 8.194, 0.387> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<-0.433, 9.433, -0.07> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-0.968, 9.414, -1.277> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<-3.272, 6.1, 0.81> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-3.956, 5.866, -0.194> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<-3.702, 6.832, 1.835> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<-5.029, 7.441, 1.848> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-5.13, 8.537, 0.784> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-4.166, 9.713, 0.91> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-4.286, 10.599, -0.327> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-4.446, 10.489, 2.194> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-6.106, 6.397, 1.59> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-7.045, 6.636, 0.825> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<-5.951, 5.23, 2.207> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<-6.927, 4.172, 2.03> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-6.645, 3.222, 0.88> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-7.052, 2.067, 0.941> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<-5.956, 3.69, -0.16> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<-5.635, 2.853, -1.321> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-5.225, 3.724, -2.501> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-6.336, 4.15, -3.429> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-5.784, 4.93, -4.602> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-5.436, 4.315, -5.641> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<-5.664, 6.164, -4.464> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<-4.51, 1.859, -1.042> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-3.507, 2.207, -0.417> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<-4.657, 0.632, -1.529> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<-3.627, -0.372, -1.317> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-4.139, -1.779, -1.63> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-3.119, -2.907, -1.415> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-2.683, -2.984, 0.052> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-3.712, -4.227, -1.875> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-2.433, -0.064, -2.197> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-2.563, 0.076, -3.416> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<-1.275, 0.039, -1.561> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<-0.029, 0.319, -2.25> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<0.933, 1.158, -1.349> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<2.267, 1.385, -2.04> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<0.302, 2.488, -0.998> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<0.673, -0.981, -2.635> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<0.844, -1.283, -3.812> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<1.022, -1.789, -1.643> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<1.758, -3.006, -1.917> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<3.195, -2.602, -2.221> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<3.976, -3.606, -2.937> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<4.836, -4.521, -2.399> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<4.022, -3.783, -4.352> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<4.94, -4.826, -4.608> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<3.386, -3.158, -5.432> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<5.42, -5.256, -3.397> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<5.237, -5.259, -5.912> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<3.684, -3.585, -6.726> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<4.602, -4.626, -6.951> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<1.773, -3.873, -0.677> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<1.585, -3.361, 0.426> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<2.014, -5.172, -0.856> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<2.114, -6.109, 0.259> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<0.845, -6.938, 0.433> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<-0.718, -6.026, 0.545> 1.848}
  texture {
    pigment {color rgb <1, 0.784314, 0.196078>}
  }
}
object {sphere {<3.262, -7.074, -0.001> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<3.414, -7.586, -1.11> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<4.095, -7.29, 1.009> 1.5}
  texture {
    pigment {color rgb <0.560784, 0.560784, 1>}
  }
}
object {sphere {<5.189, -8.237, 0.876> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<6.425, -7.842, 1.72> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<7.055, -6.574, 1.178> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<6.044, -7.661, 3.086> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<4.649, -9.586, 1.351> 1.872}
  texture {
    pigment {color rgb <0.784314, 0.784314, 0.784314>}
  }
}
object {sphere {<4.098, -9.696, 2.462> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
object {sphere {<4.742, -10.595, 0.494> 1.4}
  texture {
    pigment {color rgb <0.941176, 0, 0>}
  }
}
