// compare_tiny.pov: a tiny scene for `flypath compare` tests that reads
// orientation at a glance: a checker floor and coloured axis markers
// (+x red, +y green, +z blue). flypath adds the camera.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <0.5, 0.6, 0.8> }
light_source { <3, 10, -4> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } }
sphere { <0, 0.3, 0>, 0.3 pigment { color rgb 1 } }
cylinder { <0, 0.3, 0>, <2, 0.3, 0>, 0.12 pigment { color rgb <1, 0, 0> } }
cylinder { <0, 0.3, 0>, <0, 2.3, 0>, 0.12 pigment { color rgb <0, 1, 0> } }
cylinder { <0, 0.3, 0>, <0, 0.3, 2>, 0.12 pigment { color rgb <0, 0, 1> } }
