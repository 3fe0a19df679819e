// flypath showcase scene: "city", an exterior designed for reading the
// camera's heading and height at a glance.
//
//   * Compass rose in the central plaza at the origin, lying on the ground:
//     N = +z (red arm), E = +x, S = -z, W = -x, each labelled with a letter
//     whose top points away from the centre.
//   * Two avenues cross at the plaza: "north-south" along z (light grey) and
//     "east-west" along x (darker). Side streets every 20 m.
//   * One landmark at the end of each avenue, 90 m out:
//       N (+z)  blue dome          E (+x)  red-and-white radio mast
//       S (-z)  yellow gate arch   W (-x)  green pyramid
//   * Horizon: snowy mountains in the north, low hills elsewhere, sky with
//     clouds. The sun stands high in the south-east, so shadows fall towards
//     the north-west.
//   * Axis markers at the origin like the gallery's (+x red, +y green,
//     +z blue), 6 m long, standing on the rose.
//
// Buildings are boxes on a seeded grid (the same city every render). `clock`
// (seconds; flypath passes the path's time as +K) only drifts the clouds,
// by about 7 degrees of sky per minute; everything else is static.
// Only standard include files are used, no file I/O. Units: metres.

#version 3.7;

#include "colors.inc"

global_settings { assumed_gamma 1.0 max_trace_level 5 }

// Stand-alone camera: flypath declares flypath_frame and adds its own camera.
#ifndef (flypath_frame)
camera {
    perspective
    location <0, 36, -80>
    look_at <0, 8, 0>
    right x * image_width / image_height
    up y
    angle 60
}
#end

// ---------------------------------------------------------------- light, sky
light_source { <3000, 6000, -4000> color rgb <1.0, 0.97, 0.90> * 1.1 }
// A weak shadowless fill from the opposite side, so shaded faces are not black.
light_source { <-3000, 2000, 4000> color rgb <0.55, 0.62, 0.75> * 0.35 shadowless }
#default { finish { ambient 0.10 diffuse 0.75 } }

sky_sphere {
    pigment {
        gradient y
        color_map {
            [0.00 color rgb <0.88, 0.91, 0.96>]
            [0.12 color rgb <0.58, 0.74, 0.95>]
            [0.50 color rgb <0.26, 0.46, 0.86>]
            [1.00 color rgb <0.12, 0.25, 0.68>]
        }
    }
    pigment {
        bozo
        turbulence 0.6
        octaves 4
        color_map {
            [0.00 color rgbt <1, 1, 1, 1>]
            [0.55 color rgbt <1, 1, 1, 1>]
            [0.75 color rgbt <1, 1, 1, 0.35>]
            [1.00 color rgbt <0.92, 0.93, 0.96, 0.15>]
        }
        scale <0.25, 0.06, 0.25>
        translate <clock * 0.002, 0, clock * 0.001>
    }
}

// ---------------------------------------------------------------- ground
#declare CityR = 64;  // city blocks within |x|, |z| < CityR
plane {
    y, 0
    texture {
        pigment {
            bozo
            color_map { [0 color rgb <0.24, 0.40, 0.14>] [1 color rgb <0.40, 0.52, 0.20>] }
            scale 12
        }
    }
}
// Pavement under the city, then the streets on top of it.
box { <-CityR, -0.05, -CityR>, <CityR, 0.02, CityR> pigment { color rgb 0.58 } }
#declare Asphalt = pigment { color rgb 0.22 };
#declare I = -60;
#while (I <= 60)
    #if (I != 0)
        box { <I - 2.5, 0, -CityR>, <I + 2.5, 0.03, CityR> pigment { Asphalt } }
        box { <-CityR, 0, I - 2.5>, <CityR, 0.03, I + 2.5> pigment { Asphalt } }
    #end
    #declare I = I + 20;
#end
// The two avenues, running out to the landmarks.
box { <-3.5, 0, -100>, <3.5, 0.04, 100> pigment { color rgb 0.70 } }   // N-S, light
box { <-100, 0, -3.5>, <100, 0.04, 3.5> pigment { color rgb 0.34 } }   // E-W, dark

// ---------------------------------------------------------------- compass rose
// Plaza disc, then the rose (flat prisms, 5 cm high) and letters.
cylinder { <0, 0, 0>, <0, 0.05, 0>, 14 pigment { color rgb <0.82, 0.78, 0.70> } }
cylinder { <0, 0, 0>, <0, 0.06, 0>, 12.2 pigment { color rgb <0.30, 0.28, 0.26> } }
cylinder { <0, 0, 0>, <0, 0.07, 0>, 11.8 pigment { color rgb <0.90, 0.87, 0.80> } }

// A kite-shaped arm pointing along +z, length L, half-width Wd, in two halves
// (light and dark) for the classic relief look.
#macro RoseArm(L, Wd, Light, Dark, H)
    union {
        prism { linear_spline 0, H, 4, <0, 0>, <Wd, Wd>, <0, L>, <0, 0> pigment { color Light } }
        prism { linear_spline 0, H, 4, <0, 0>, <-Wd, Wd>, <0, L>, <0, 0> pigment { color Dark } }
    }
#end
union {
    // North arm red, the other cardinal arms dark grey and white.
    object { RoseArm(10, 1.6, rgb <0.95, 0.15, 0.10>, rgb <0.55, 0.05, 0.05>, 0.10) }
    object { RoseArm(9, 1.6, rgb 0.95, rgb 0.25, 0.10) rotate y * 90 }
    object { RoseArm(9, 1.6, rgb 0.95, rgb 0.25, 0.10) rotate y * 180 }
    object { RoseArm(9, 1.6, rgb 0.95, rgb 0.25, 0.10) rotate y * 270 }
    // Intercardinal arms, shorter and lower.
    #declare I = 0;
    #while (I < 4)
        object { RoseArm(5.5, 1.2, rgb <0.85, 0.75, 0.45>, rgb <0.45, 0.38, 0.20>, 0.09)
                 rotate y * (45 + 90 * I) }
        #declare I = I + 1;
    #end
    translate y * 0.07
}

#macro GroundLetter(L, S, Ang, R, Col)
    #local T = text { ttf "timrom.ttf" L 0.1, 0 }
    #local Mn = min_extent(T);
    #local Mx = max_extent(T);
    object {
        T
        translate <-(Mn.x + Mx.x) / 2, -(Mn.y + Mx.y) / 2, -0.1>
        scale <S, S, 1>
        rotate x * 90            // lie flat, glyph top towards +z, face up
        translate <0, 0.07, R>
        rotate y * Ang           // then swing round to its heading
        pigment { color Col }
    }
#end
object { GroundLetter("N", 3.2, 0, 10.3 + 1.6, rgb <0.80, 0.05, 0.05>) }
object { GroundLetter("E", 2.6, 90, 9.3 + 1.4, rgb 0.1) }
object { GroundLetter("S", 2.6, 180, 9.3 + 1.4, rgb 0.1) }
object { GroundLetter("W", 2.6, 270, 9.3 + 1.4, rgb 0.1) }

// Axis markers on the rose, 6 m long.
#macro Arrow(Dir, Col)
    union {
        cylinder { 0, Dir * 5, 0.18 }
        cone { Dir * 5, 0.5, Dir * 6.2, 0 }
        pigment { color Col }
        finish { ambient 0.2 diffuse 0.8 specular 0.3 roughness 0.02 }
    }
#end
union {
    object { Arrow(x, rgb <0.95, 0.05, 0.05>) }
    object { Arrow(y, rgb <0.05, 0.85, 0.05>) }
    object { Arrow(z, rgb <0.05, 0.15, 0.95>) }
    sphere { 0, 0.45 pigment { color White } }
    translate y * 0.35
}

// ---------------------------------------------------------------- buildings
#declare Seed = seed(7121);
#macro Building(X0, Z0, X1, Z1, H, Col)
    box {
        <X0, 0, Z0>, <X1, H, Z1>
        texture {
            pigment {
                gradient y
                color_map {
                    [0.00 color Col] [0.62 color Col]
                    [0.62 color rgb <0.16, 0.20, 0.28>] [1.00 color rgb <0.16, 0.20, 0.28>]
                }
                scale 3.2
            }
        }
    }
    // flat roof slab in a darker tone
    box { <X0 - 0.2, H, Z0 - 0.2>, <X1 + 0.2, H + 0.4, Z1 + 0.2> pigment { color Col * 0.6 } }
#end

// Blocks are centred at (+-10, +-10) + 20 k; the four blocks touching the
// plaza stay low, so the rose is visible from the streets.
#declare BX = -50;
#while (BX <= 50)
    #declare BZ = -50;
    #while (BZ <= 50)
        #declare D = max(abs(BX), abs(BZ));
        #if (abs(BX) > 10 | abs(BZ) > 10)
            // each block: two buildings side by side, heights random
            #declare H1 = 6 + rand(Seed) * (D < 35 ? 22 : 12);
            #declare H2 = 5 + rand(Seed) * (D < 35 ? 18 : 10);
            // colour family by quadrant helps too: warm east, cool west
            #declare Tone = 0.6 + 0.3 * rand(Seed);
            #if (BX > 0)
                #declare Col = rgb <0.85, 0.62 + 0.15 * rand(Seed), 0.50> * Tone;
            #else
                #declare Col = rgb <0.55, 0.65 + 0.15 * rand(Seed), 0.82> * Tone;
            #end
            #if (rand(Seed) < 0.5)
                Building(BX - 6, BZ - 6, BX - 0.5, BZ + 6, H1, Col)
                Building(BX + 0.5, BZ - 6, BX + 6, BZ + 6, H2, Col * 0.9)
            #else
                Building(BX - 6, BZ - 6, BX + 6, BZ - 0.5, H1, Col)
                Building(BX - 6, BZ + 0.5, BX + 6, BZ + 6, H2, Col * 0.9)
            #end
        #else
            // plaza-side blocks: low trees in a small park
            #declare K = 0;
            #while (K < 3)
                // keep to the outer corner of the block, clear of the rose
                #declare TX = BX + (BX > 0 ? 1 : -1) * (1.5 + rand(Seed) * 4);
                #declare TZ = BZ + (BZ > 0 ? 1 : -1) * (1.5 + rand(Seed) * 4);
                union {
                    cylinder { <TX, 0, TZ>, <TX, 2, TZ>, 0.25 pigment { color rgb <0.35, 0.22, 0.1> } }
                    sphere { <TX, 3.2, TZ>, 1.8 pigment { color rgb <0.15, 0.42, 0.12> } }
                }
                #declare K = K + 1;
            #end
        #end
        #declare BZ = BZ + 20;
    #end
    #declare BX = BX + 20;
#end

// ---------------------------------------------------------------- landmarks
// North: blue dome on a drum.
union {
    cylinder { 0, y * 10, 14 pigment { color rgb <0.88, 0.86, 0.80> } }
    sphere { y * 10, 12 scale <1, 1.1, 1> pigment { color rgb <0.10, 0.30, 0.85> }
             finish { specular 0.5 roughness 0.01 } }
    cylinder { y * 22, y * 28, 0.5 pigment { color rgb <0.95, 0.80, 0.20> } }
    translate <0, 0, 92>
}
// East: red-and-white radio mast.
union {
    cone { 0, 2.4, y * 70, 0.6
        pigment { gradient y color_map {
            [0.0 color rgb <0.90, 0.08, 0.06>] [0.5 color rgb <0.90, 0.08, 0.06>]
            [0.5 color White] [1.0 color White] } scale 10 } }
    sphere { y * 70, 1.2 pigment { color rgb <1.0, 0.2, 0.1> } finish { ambient 0.6 } }
    box { <-5, 0, -5>, <5, 3, 5> pigment { color rgb 0.6 } }
    translate <92, 0, 0>
}
// South: yellow gate arch over the avenue.
union {
    box { <-11, 0, -1.5>, <-7, 18, 1.5> }
    box { <7, 0, -1.5>, <11, 18, 1.5> }
    difference {
        box { <-11, 12, -1.5>, <11, 24, 1.5> }
        cylinder { <0, 12, -2>, <0, 12, 2>, 7 }
    }
    pigment { color rgb <0.95, 0.78, 0.15> }
    translate <0, 0, -92>
}
// West: green pyramid.
prism {
    conic_sweep linear_spline 0, 1, 5,
    <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>
    rotate x * 180
    translate y * 1
    scale <16, 26, 16>
    pigment { color rgb <0.20, 0.65, 0.30> }
    translate <-92, 0, 0>
}

// ---------------------------------------------------------------- horizon
// One height field, 4 km across, flat (and buried) under the city, rising to
// low hills all round and to snowy mountains in the north. Function
// coordinates (x, y) in [0, 1] map to world x and -z (hence 1 - y for north).
#declare HillNoise = function { pattern { bozo turbulence 0.5 octaves 4 scale 0.11 } }
#declare Ring = function(u, v) { min(max((sqrt(pow(u - 0.5, 2) + pow(v - 0.5, 2)) - 0.12) * 5, 0), 1) }
#declare North = function(u, v) { 0.2 + 0.8 * min(max((v - 0.55) * 4, 0), 1) }
height_field {
    function 192, 192 { HillNoise(x, y, 0) * Ring(x, y) * North(x, 1 - y) }
    // no `smooth`: its interpolated normals leave black specks on the ridges
    translate <-0.5, 0, -0.5>
    scale <4000, 520, 4000>
    translate y * -2
    texture {
        pigment { gradient y color_map {
            [0.00 color rgb <0.28, 0.42, 0.20>] [0.12 color rgb <0.33, 0.42, 0.26>]
            [0.30 color rgb <0.45, 0.44, 0.40>] [0.44 color rgb <0.52, 0.50, 0.48>] [0.50 color rgb <0.95, 0.96, 1.00>]
            [1.00 color rgb <1, 1, 1>] }
            scale 520 }
        finish { ambient 0.15 diffuse 0.8 }
    }
}
