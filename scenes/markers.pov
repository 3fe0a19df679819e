// flypath calibration scene: "markers", seven emissive balls at known positions on
// black, for comparing renderers pixel by pixel (tests/blender_proof_test.cpp).
// scenes/markers_blend.py builds the same balls as a Blender scene: it reads the
// Marker(...) lines below, so this file is the one list of them. Keep each call on one
// line, as written: Marker(<x, y, z>, radius, <r, g, b>).
//
// Colours are 0 or 1 per channel, so every renderer's transfer curve leaves them alone
// and a pixel's colour names its ball. Emission only: no lights, no shading, no
// antialiasing needed. Units: metres, POV-Ray's frame (+y up).

#version 3.7;

global_settings { assumed_gamma 1.0 ambient_light 0 }
background { rgb 0 }

#macro Marker(Centre, Radius, Colour)
  sphere { Centre, Radius
    pigment { rgb Colour }
    finish { ambient 0 diffuse 0 specular 0 emission 1 }
    no_shadow
  }
#end

Marker(<-1.2, 0.2, 0>, 0.18, <1, 0, 0>)
Marker(<1.2, 0.3, 0.4>, 0.18, <0, 1, 0>)
Marker(<0, 2.0, -0.6>, 0.18, <0, 0, 1>)
Marker(<-0.6, 1.6, 1.0>, 0.18, <1, 1, 0>)
Marker(<0.8, 1.8, -1.0>, 0.18, <0, 1, 1>)
Marker(<0.3, 0.0, -1.2>, 0.18, <1, 0, 1>)
Marker(<0, 1, 0>, 0.18, <1, 1, 1>)

#ifndef (flypath_frame)
camera { perspective location <0, 1.2, -8> right x*4/3 up y angle 40 look_at <0, 1, 0> }
#end
