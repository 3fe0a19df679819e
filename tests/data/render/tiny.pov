// A tiny scene for flypath's render tests: renders in a few milliseconds at
// 64x48 and shows which way the camera looks (red +x, green +y, blue +z).
#version 3.7;
#include "colors.inc"
#include "tiny_parts.inc"
global_settings { assumed_gamma 1.0 }
background { rgb <0.6, 0.7, 0.9> }
light_source { <4, 10, -6> color White }
plane { y, -1 pigment { checker rgb 0.9 rgb 0.2 } }
object { TinyMarkers }
#ifndef (flypath_frame)
camera { location <0, 1, -6> look_at <0, 0, 0> }
#end
