#version 3.7;
fog { distance 10 color }
