// File: pept_bs.inc
// Creator: RasMol Version 2.7.6.0
// Version: POV-Ray Version 3
// Objects for POV-Ray Version 3

object {
   sphere { < 4.868 , -17.808 , 25.188 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < 3.984 , -16.72 , 25.696 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 4.632 , -16.02 , 26.888 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 6.016 , -15.468 , 26.564 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 6.34 , -14.364 , 27.056 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < 6.784 , -16.128 , 25.836 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < 3.788 , -15.752 , 24.544 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 4.456 , -15.888 , 23.516 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < 2.908 , -14.768 , 24.708 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < 2.636 , -13.824 , 23.632 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 1.196 , -13.996 , 23.132 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 0.724 , -15.68 , 22.636 > 0.5 }
    texture {
      pigment {color rgbt <1, 0.784314, 0.196078, T>}
      finish {F}
    }
}
object {
   sphere { < 2.84 , -12.364 , 24.012 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 3.024 , -12.036 , 25.188 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < 2.792 , -11.504 , 22.996 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < 2.92 , -10.056 , 23.148 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 4.224 , -9.564 , 22.552 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 1.736 , -9.416 , 22.436 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 1.332 , -9.864 , 21.36 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < 1.172 , -8.376 , 23.036 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < 0.004 , -7.712 , 22.468 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -1.232 , -7.992 , 23.344 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -1.5 , -9.456 , 23.636 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -0.828 , -10.264 , 24.528 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -2.504 , -10.284 , 23.036 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -2.388 , -11.576 , 23.608 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -3.5 , -10.056 , 22.068 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -1.36 , -11.532 , 24.512 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < -3.228 , -12.636 , 23.248 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -4.336 , -11.12 , 21.704 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -4.192 , -12.388 , 22.296 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 0.228 , -6.212 , 22.372 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 0.752 , -5.592 , 23.296 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < -0.132 , -5.632 , 21.232 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < -0.004 , -4.204 , 21.04 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 0.788 , -3.868 , 19.78 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 0.936 , -2.396 , 19.548 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 0.58 , -1.616 , 18.496 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 1.468 , -1.54 , 20.492 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < 1.428 , -0.3 , 20.036 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 0.896 , -0.32 , 18.828 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < -1.408 , -3.636 , 20.916 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -2.092 , -3.868 , 19.912 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < -1.836 , -2.904 , 21.94 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < -3.164 , -2.292 , 21.956 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -3.264 , -1.196 , 20.892 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -2.3 , -0.02 , 21.016 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -2.42 , 0.86 , 19.78 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -2.58 , 0.752 , 22.3 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -4.24 , -3.336 , 21.696 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -5.18 , -3.1 , 20.932 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < -4.084 , -4.504 , 22.312 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < -5.06 , -5.564 , 22.136 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -4.78 , -6.512 , 20.988 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -5.188 , -7.668 , 21.048 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < -4.092 , -6.044 , 19.948 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < -3.768 , -6.88 , 18.784 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -3.36 , -6.012 , 17.604 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -4.472 , -5.584 , 16.676 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -3.92 , -4.804 , 15.504 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -3.572 , -5.42 , 14.464 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < -3.8 , -3.572 , 15.644 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < -2.644 , -7.876 , 19.064 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -1.64 , -7.528 , 19.688 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < -2.792 , -9.104 , 18.576 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < -1.76 , -10.108 , 18.788 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -2.272 , -11.512 , 18.476 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -1.252 , -12.64 , 18.692 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -0.816 , -12.72 , 20.16 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -1.848 , -13.96 , 18.232 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -0.568 , -9.8 , 17.908 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < -0.696 , -9.66 , 16.692 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < 0.588 , -9.696 , 18.544 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < 1.832 , -9.416 , 17.856 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 2.796 , -8.576 , 18.756 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 4.128 , -8.348 , 18.068 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 2.164 , -7.248 , 19.108 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 2.536 , -10.716 , 17.472 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 2.708 , -11.016 , 16.296 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < 2.884 , -11.524 , 18.464 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < 3.62 , -12.74 , 18.188 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 5.056 , -12.336 , 17.884 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 5.84 , -13.34 , 17.168 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 6.7 , -14.256 , 17.708 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 5.884 , -13.516 , 15.756 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 6.804 , -14.56 , 15.5 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 5.248 , -12.892 , 14.676 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 7.284 , -14.992 , 16.708 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < 7.1 , -14.992 , 14.196 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 5.548 , -13.32 , 13.38 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 6.464 , -14.36 , 13.156 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 3.636 , -13.608 , 19.428 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 3.448 , -13.096 , 20.532 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < 3.876 , -14.908 , 19.252 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < 3.976 , -15.844 , 20.364 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 2.708 , -16.672 , 20.54 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 1.144 , -15.76 , 20.652 > 0.5 }
    texture {
      pigment {color rgbt <1, 0.784314, 0.196078, T>}
      finish {F}
    }
}
object {
   sphere { < 5.124 , -16.808 , 20.104 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 5.276 , -17.32 , 18.996 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < 5.956 , -17.024 , 21.116 > 0.5 }
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   sphere { < 7.052 , -17.972 , 20.984 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 8.288 , -17.576 , 21.828 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 8.916 , -16.308 , 21.284 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 7.908 , -17.396 , 23.192 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < 6.512 , -19.32 , 21.456 > 0.5 }
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   sphere { < 5.96 , -19.432 , 22.568 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   sphere { < 6.604 , -20.328 , 20.6 > 0.5 }
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<6.604, -20.328, 20.6> <6.558, -19.824, 21.028> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<6.558, -19.824, 21.028> <6.512, -19.32, 21.456> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<5.96, -19.432, 22.568> <6.236, -19.376, 22.012> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<6.236, -19.376, 22.012> <6.512, -19.32, 21.456> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.512, -19.32, 21.456> <6.782, -18.646, 21.22> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.782, -18.646, 21.22> <7.052, -17.972, 20.984> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<7.908, -17.396, 23.192> <8.098, -17.486, 22.51> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<8.098, -17.486, 22.51> <8.288, -17.576, 21.828> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<8.916, -16.308, 21.284> <8.602, -16.942, 21.556> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<8.602, -16.942, 21.556> <8.288, -17.576, 21.828> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<8.288, -17.576, 21.828> <7.67, -17.774, 21.406> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<7.67, -17.774, 21.406> <7.052, -17.972, 20.984> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<7.052, -17.972, 20.984> <6.504, -17.498, 21.05> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.504, -17.498, 21.05> <5.956, -17.024, 21.116> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<5.956, -17.024, 21.116> <5.54, -16.916, 20.61> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<5.54, -16.916, 20.61> <5.124, -16.808, 20.104> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<5.276, -17.32, 18.996> <5.2, -17.064, 19.55> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<5.2, -17.064, 19.55> <5.124, -16.808, 20.104> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<5.124, -16.808, 20.104> <4.55, -16.326, 20.234> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<4.55, -16.326, 20.234> <3.976, -15.844, 20.364> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<1.144, -15.76, 20.652> <1.926, -16.216, 20.596> 0.2}
    texture {
      pigment {color rgbt <1, 0.784314, 0.196078, T>}
      finish {F}
    }
}
object {
   cylinder {<1.926, -16.216, 20.596> <2.708, -16.672, 20.54> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<1.144, -15.76, 20.652> <0.934, -15.72, 21.644> 0.2}
    texture {
      pigment {color rgbt <1, 0.784314, 0.196078, T>}
      finish {F}
    }
}
object {
   cylinder {<0.934, -15.72, 21.644> <0.724, -15.68, 22.636> 0.2}
    texture {
      pigment {color rgbt <1, 0.784314, 0.196078, T>}
      finish {F}
    }
}
object {
   cylinder {<2.708, -16.672, 20.54> <3.342, -16.258, 20.452> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<3.342, -16.258, 20.452> <3.976, -15.844, 20.364> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<3.976, -15.844, 20.364> <3.926, -15.376, 19.808> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<3.926, -15.376, 19.808> <3.876, -14.908, 19.252> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<3.876, -14.908, 19.252> <3.756, -14.258, 19.34> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<3.756, -14.258, 19.34> <3.636, -13.608, 19.428> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<3.448, -13.096, 20.532> <3.542, -13.352, 19.98> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<3.542, -13.352, 19.98> <3.636, -13.608, 19.428> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<3.636, -13.608, 19.428> <3.628, -13.174, 18.808> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<3.628, -13.174, 18.808> <3.62, -12.74, 18.188> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.464, -14.36, 13.156> <6.782, -14.676, 13.676> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.782, -14.676, 13.676> <7.1, -14.992, 14.196> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.464, -14.36, 13.156> <6.006, -13.84, 13.268> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.006, -13.84, 13.268> <5.548, -13.32, 13.38> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<5.548, -13.32, 13.38> <5.398, -13.106, 14.028> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<5.398, -13.106, 14.028> <5.248, -12.892, 14.676> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<7.1, -14.992, 14.196> <6.952, -14.776, 14.848> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.952, -14.776, 14.848> <6.804, -14.56, 15.5> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<7.284, -14.992, 16.708> <7.044, -14.776, 16.104> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<7.044, -14.776, 16.104> <6.804, -14.56, 15.5> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<7.284, -14.992, 16.708> <6.992, -14.624, 17.208> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<6.992, -14.624, 17.208> <6.7, -14.256, 17.708> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<5.248, -12.892, 14.676> <5.566, -13.204, 15.216> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<5.566, -13.204, 15.216> <5.884, -13.516, 15.756> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.804, -14.56, 15.5> <6.344, -14.038, 15.628> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.344, -14.038, 15.628> <5.884, -13.516, 15.756> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<5.884, -13.516, 15.756> <5.862, -13.428, 16.462> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<5.862, -13.428, 16.462> <5.84, -13.34, 17.168> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.7, -14.256, 17.708> <6.27, -13.798, 17.438> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.27, -13.798, 17.438> <5.84, -13.34, 17.168> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<5.84, -13.34, 17.168> <5.448, -12.838, 17.526> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<5.448, -12.838, 17.526> <5.056, -12.336, 17.884> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<5.056, -12.336, 17.884> <4.338, -12.538, 18.036> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<4.338, -12.538, 18.036> <3.62, -12.74, 18.188> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<3.62, -12.74, 18.188> <3.252, -12.132, 18.326> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<3.252, -12.132, 18.326> <2.884, -11.524, 18.464> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<2.884, -11.524, 18.464> <2.71, -11.12, 17.968> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<2.71, -11.12, 17.968> <2.536, -10.716, 17.472> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<2.708, -11.016, 16.296> <2.622, -10.866, 16.884> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<2.622, -10.866, 16.884> <2.536, -10.716, 17.472> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<2.536, -10.716, 17.472> <2.184, -10.066, 17.664> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<2.184, -10.066, 17.664> <1.832, -9.416, 17.856> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<2.164, -7.248, 19.108> <2.48, -7.912, 18.932> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<2.48, -7.912, 18.932> <2.796, -8.576, 18.756> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<4.128, -8.348, 18.068> <3.462, -8.462, 18.412> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<3.462, -8.462, 18.412> <2.796, -8.576, 18.756> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<2.796, -8.576, 18.756> <2.314, -8.996, 18.306> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<2.314, -8.996, 18.306> <1.832, -9.416, 17.856> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<1.832, -9.416, 17.856> <1.21, -9.556, 18.2> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<1.21, -9.556, 18.2> <0.588, -9.696, 18.544> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<0.588, -9.696, 18.544> <0.01, -9.748, 18.226> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<0.01, -9.748, 18.226> <-0.568, -9.8, 17.908> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-0.696, -9.66, 16.692> <-0.632, -9.73, 17.3> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<-0.632, -9.73, 17.3> <-0.568, -9.8, 17.908> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-0.568, -9.8, 17.908> <-1.164, -9.954, 18.348> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.164, -9.954, 18.348> <-1.76, -10.108, 18.788> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.848, -13.96, 18.232> <-1.55, -13.3, 18.462> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.55, -13.3, 18.462> <-1.252, -12.64, 18.692> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-0.816, -12.72, 20.16> <-1.034, -12.68, 19.426> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.034, -12.68, 19.426> <-1.252, -12.64, 18.692> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.252, -12.64, 18.692> <-1.762, -12.076, 18.584> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.762, -12.076, 18.584> <-2.272, -11.512, 18.476> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.272, -11.512, 18.476> <-2.016, -10.81, 18.632> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.016, -10.81, 18.632> <-1.76, -10.108, 18.788> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.76, -10.108, 18.788> <-2.276, -9.606, 18.682> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.276, -9.606, 18.682> <-2.792, -9.104, 18.576> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.792, -9.104, 18.576> <-2.718, -8.49, 18.82> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.718, -8.49, 18.82> <-2.644, -7.876, 19.064> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.64, -7.528, 19.688> <-2.142, -7.702, 19.376> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.142, -7.702, 19.376> <-2.644, -7.876, 19.064> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.644, -7.876, 19.064> <-3.206, -7.378, 18.924> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.206, -7.378, 18.924> <-3.768, -6.88, 18.784> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.8, -3.572, 15.644> <-3.86, -4.188, 15.574> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.86, -4.188, 15.574> <-3.92, -4.804, 15.504> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.572, -5.42, 14.464> <-3.746, -5.112, 14.984> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.746, -5.112, 14.984> <-3.92, -4.804, 15.504> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.92, -4.804, 15.504> <-4.196, -5.194, 16.09> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.196, -5.194, 16.09> <-4.472, -5.584, 16.676> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.472, -5.584, 16.676> <-3.916, -5.798, 17.14> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.916, -5.798, 17.14> <-3.36, -6.012, 17.604> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.36, -6.012, 17.604> <-3.564, -6.446, 18.194> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.564, -6.446, 18.194> <-3.768, -6.88, 18.784> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.768, -6.88, 18.784> <-3.93, -6.462, 19.366> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.93, -6.462, 19.366> <-4.092, -6.044, 19.948> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.092, -6.044, 19.948> <-4.436, -6.278, 20.468> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.436, -6.278, 20.468> <-4.78, -6.512, 20.988> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-5.188, -7.668, 21.048> <-4.984, -7.09, 21.018> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.984, -7.09, 21.018> <-4.78, -6.512, 20.988> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.78, -6.512, 20.988> <-4.92, -6.038, 21.562> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.92, -6.038, 21.562> <-5.06, -5.564, 22.136> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-5.06, -5.564, 22.136> <-4.572, -5.034, 22.224> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.572, -5.034, 22.224> <-4.084, -4.504, 22.312> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.084, -4.504, 22.312> <-4.162, -3.92, 22.004> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.162, -3.92, 22.004> <-4.24, -3.336, 21.696> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-5.18, -3.1, 20.932> <-4.71, -3.218, 21.314> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.71, -3.218, 21.314> <-4.24, -3.336, 21.696> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.24, -3.336, 21.696> <-3.702, -2.814, 21.826> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.702, -2.814, 21.826> <-3.164, -2.292, 21.956> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.58, 0.752, 22.3> <-2.44, 0.366, 21.658> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.44, 0.366, 21.658> <-2.3, -0.02, 21.016> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.42, 0.86, 19.78> <-2.36, 0.42, 20.398> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.36, 0.42, 20.398> <-2.3, -0.02, 21.016> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.3, -0.02, 21.016> <-2.782, -0.608, 20.954> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.782, -0.608, 20.954> <-3.264, -1.196, 20.892> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.264, -1.196, 20.892> <-3.214, -1.744, 21.424> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.214, -1.744, 21.424> <-3.164, -2.292, 21.956> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.164, -2.292, 21.956> <-2.5, -2.598, 21.948> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.5, -2.598, 21.948> <-1.836, -2.904, 21.94> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.836, -2.904, 21.94> <-1.622, -3.27, 21.428> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.622, -3.27, 21.428> <-1.408, -3.636, 20.916> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.092, -3.868, 19.912> <-1.75, -3.752, 20.414> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.75, -3.752, 20.414> <-1.408, -3.636, 20.916> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.408, -3.636, 20.916> <-0.706, -3.92, 20.978> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-0.706, -3.92, 20.978> <-0.004, -4.204, 21.04> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<0.896, -0.32, 18.828> <1.162, -0.31, 19.432> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<1.162, -0.31, 19.432> <1.428, -0.3, 20.036> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<0.896, -0.32, 18.828> <0.738, -0.968, 18.662> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<0.738, -0.968, 18.662> <0.58, -1.616, 18.496> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<1.428, -0.3, 20.036> <1.448, -0.92, 20.264> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<1.448, -0.92, 20.264> <1.468, -1.54, 20.492> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<1.468, -1.54, 20.492> <1.202, -1.968, 20.02> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<1.202, -1.968, 20.02> <0.936, -2.396, 19.548> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<0.58, -1.616, 18.496> <0.758, -2.006, 19.022> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<0.758, -2.006, 19.022> <0.936, -2.396, 19.548> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<0.936, -2.396, 19.548> <0.862, -3.132, 19.664> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<0.862, -3.132, 19.664> <0.788, -3.868, 19.78> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<0.788, -3.868, 19.78> <0.392, -4.036, 20.41> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<0.392, -4.036, 20.41> <-0.004, -4.204, 21.04> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-0.004, -4.204, 21.04> <-0.068, -4.918, 21.136> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-0.068, -4.918, 21.136> <-0.132, -5.632, 21.232> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<-0.132, -5.632, 21.232> <0.048, -5.922, 21.802> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<0.048, -5.922, 21.802> <0.228, -6.212, 22.372> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<0.752, -5.592, 23.296> <0.49, -5.902, 22.834> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<0.49, -5.902, 22.834> <0.228, -6.212, 22.372> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<0.228, -6.212, 22.372> <0.116, -6.962, 22.42> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<0.116, -6.962, 22.42> <0.004, -7.712, 22.468> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.192, -12.388, 22.296> <-3.71, -12.512, 22.772> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.71, -12.512, 22.772> <-3.228, -12.636, 23.248> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.192, -12.388, 22.296> <-4.264, -11.754, 22> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.264, -11.754, 22> <-4.336, -11.12, 21.704> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-4.336, -11.12, 21.704> <-3.918, -10.588, 21.886> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.918, -10.588, 21.886> <-3.5, -10.056, 22.068> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.228, -12.636, 23.248> <-2.808, -12.106, 23.428> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.808, -12.106, 23.428> <-2.388, -11.576, 23.608> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.36, -11.532, 24.512> <-1.094, -10.898, 24.52> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.094, -10.898, 24.52> <-0.828, -10.264, 24.528> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.36, -11.532, 24.512> <-1.874, -11.554, 24.06> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.874, -11.554, 24.06> <-2.388, -11.576, 23.608> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.5, -10.056, 22.068> <-3.002, -10.17, 22.552> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-3.002, -10.17, 22.552> <-2.504, -10.284, 23.036> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.388, -11.576, 23.608> <-2.446, -10.93, 23.322> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.446, -10.93, 23.322> <-2.504, -10.284, 23.036> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.504, -10.284, 23.036> <-2.002, -9.87, 23.336> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-2.002, -9.87, 23.336> <-1.5, -9.456, 23.636> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-0.828, -10.264, 24.528> <-1.164, -9.86, 24.082> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.164, -9.86, 24.082> <-1.5, -9.456, 23.636> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.5, -9.456, 23.636> <-1.366, -8.724, 23.49> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.366, -8.724, 23.49> <-1.232, -7.992, 23.344> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-1.232, -7.992, 23.344> <-0.614, -7.852, 22.906> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<-0.614, -7.852, 22.906> <0.004, -7.712, 22.468> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<0.004, -7.712, 22.468> <0.588, -8.044, 22.752> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<0.588, -8.044, 22.752> <1.172, -8.376, 23.036> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<1.172, -8.376, 23.036> <1.454, -8.896, 22.736> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<1.454, -8.896, 22.736> <1.736, -9.416, 22.436> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<1.332, -9.864, 21.36> <1.534, -9.64, 21.898> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<1.534, -9.64, 21.898> <1.736, -9.416, 22.436> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<1.736, -9.416, 22.436> <2.328, -9.736, 22.792> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<2.328, -9.736, 22.792> <2.92, -10.056, 23.148> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<4.224, -9.564, 22.552> <3.572, -9.81, 22.85> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<3.572, -9.81, 22.85> <2.92, -10.056, 23.148> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<2.92, -10.056, 23.148> <2.856, -10.78, 23.072> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<2.856, -10.78, 23.072> <2.792, -11.504, 22.996> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<2.792, -11.504, 22.996> <2.816, -11.934, 23.504> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<2.816, -11.934, 23.504> <2.84, -12.364, 24.012> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<3.024, -12.036, 25.188> <2.932, -12.2, 24.6> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<2.932, -12.2, 24.6> <2.84, -12.364, 24.012> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<2.84, -12.364, 24.012> <2.738, -13.094, 23.822> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<2.738, -13.094, 23.822> <2.636, -13.824, 23.632> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<0.724, -15.68, 22.636> <0.96, -14.838, 22.884> 0.2}
    texture {
      pigment {color rgbt <1, 0.784314, 0.196078, T>}
      finish {F}
    }
}
object {
   cylinder {<0.96, -14.838, 22.884> <1.196, -13.996, 23.132> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<1.196, -13.996, 23.132> <1.916, -13.91, 23.382> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<1.916, -13.91, 23.382> <2.636, -13.824, 23.632> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<2.636, -13.824, 23.632> <2.772, -14.296, 24.17> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<2.772, -14.296, 24.17> <2.908, -14.768, 24.708> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<2.908, -14.768, 24.708> <3.348, -15.26, 24.626> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
object {
   cylinder {<3.348, -15.26, 24.626> <3.788, -15.752, 24.544> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<4.456, -15.888, 23.516> <4.122, -15.82, 24.03> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<4.122, -15.82, 24.03> <3.788, -15.752, 24.544> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<3.788, -15.752, 24.544> <3.886, -16.236, 25.12> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<3.886, -16.236, 25.12> <3.984, -16.72, 25.696> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.784, -16.128, 25.836> <6.4, -15.798, 26.2> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<6.4, -15.798, 26.2> <6.016, -15.468, 26.564> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.34, -14.364, 27.056> <6.178, -14.916, 26.81> 0.2}
    texture {
      pigment {color rgbt <0.941176, 0, 0, T>}
      finish {F}
    }
}
object {
   cylinder {<6.178, -14.916, 26.81> <6.016, -15.468, 26.564> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<6.016, -15.468, 26.564> <5.324, -15.744, 26.726> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<5.324, -15.744, 26.726> <4.632, -16.02, 26.888> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<4.632, -16.02, 26.888> <4.308, -16.37, 26.292> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<4.308, -16.37, 26.292> <3.984, -16.72, 25.696> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<3.984, -16.72, 25.696> <4.426, -17.264, 25.442> 0.2}
    texture {
      pigment {color rgbt <0.784314, 0.784314, 0.784314, T>}
      finish {F}
    }
}
object {
   cylinder {<4.426, -17.264, 25.442> <4.868, -17.808, 25.188> 0.2}
    texture {
      pigment {color rgbt <0.560784, 0.560784, 1, T>}
      finish {F}
    }
}
