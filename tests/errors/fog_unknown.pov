#version 3.7;
fog { distance 10 color rgb 1 fog_ofset 2 }
