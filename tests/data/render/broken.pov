// A scene with a syntax error on line 5, for the failure tests.
#version 3.7;
light_source { <4, 10, -6> color rgb 1 }
sphere { 0, 1 pigment { color rgb 1 } }
this_is_not_sdl 42
