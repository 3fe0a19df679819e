// flypath's benchmark scene: a little CPU per frame (reflections, an area
// light) from POV-Ray's standard includes only, so the benchmark measures
// rendering, not start-up. Stand-alone it renders from its own camera.
#version 3.7;
#include "colors.inc"
#include "textures.inc"
global_settings { assumed_gamma 1.0 max_trace_level 6 }
background { rgb <0.55, 0.65, 0.85> }
light_source {
  <6, 12, -8> color rgb 1.2
  area_light <2, 0, 0>, <0, 0, 2>, 3, 3 adaptive 1 jitter
}
plane { y, 0 pigment { checker rgb 0.85 rgb 0.15 scale 1 } finish { reflection 0.15 } }
#declare I = 0;
#while (I < 12)
  sphere {
    <4 * cos(I * pi / 6), 0.7, 4 * sin(I * pi / 6)>, 0.7
    pigment { color CHSV2RGB(<I * 30, 0.8, 1>) }
    finish { reflection 0.3 specular 0.6 }
  }
  #declare I = I + 1;
#end
sphere { <0, 1.5, 0>, 1.5 texture { Polished_Chrome } }
#ifndef (flypath_frame)
camera { location <0, 4, -10> look_at <0, 1, 0> right x*image_width/image_height }
#end
