// Axis markers of the tiny test scene.
#declare TinyMarkers = union {
  sphere { <2, 0, 0>, 0.5 pigment { Red } }
  sphere { <0, 2, 0>, 0.5 pigment { Green } }
  sphere { <0, 0, 2>, 0.5 pigment { Blue } }
}
