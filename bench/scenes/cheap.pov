// flypath's cheap benchmark scene: a few primitives, one point light and a
// little reflection, so that a 320x240 frame costs about 0.05 CPU-s and a
// povray start-up (about 0.065 CPU-s) weighs as much as a frame. Stand-alone
// it renders from its own camera.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.55, 0.65, 0.85> }
light_source { <6, 12, -8> color rgb 1.2 }
plane { y, 0 pigment { checker rgb 0.85 rgb 0.15 } finish { reflection 0.1 } }
sphere { <0, 1.5, 0>, 1.5 pigment { rgb <0.8, 0.3, 0.2> } finish { specular 0.5 } }
box { <-4, 0, 2>, <-2, 2, 4> pigment { rgb <0.2, 0.6, 0.3> } }
cylinder { <3, 0, 2>, <3, 3, 2>, 0.6 pigment { rgb <0.3, 0.3, 0.8> } }
#ifndef (flypath_frame)
camera { location <0, 4, -10> look_at <0, 1, 0> right x*image_width/image_height }
#end
