# markers_orbit.yaml: one turn around the gallery's axis markers, 3 m out and 3 m
# up, looking down at them (about 45 degrees) with look_at keys every 45 degrees, so
# that the floor's checker is all that is behind them. The camera starts south of
# the markers looking north (the blue +z arrow pointing away), then passes east
# (looking west, the red +x arrow pointing at the camera), north and west,
# counter-clockwise on a map. Closed: 4 s at 24 fps, 96 frames, at 320x240.
# The scene is the gallery in both renderers, so one path compares them: POV-Ray's
# scenes/gallery.pov (the default) and, with `--renderer blender`, the Blender
# version scenes/gallery_blend.py builds (README, "Blender"):
#   blender -b --factory-startup --python scenes/gallery_blend.py -- out/gallery.blend
fps: 24
closed: true
size: [320, 240]
scene: {povray: ../scenes/gallery.pov, blender: ../out/gallery.blend}
interpolation:
  orientation: squad
  position: centripetal
keys:
  - {time: 0.0, position: [0, 3, -3], look_at: [0, 0.2, 0]}
  - {time: 0.5, position: [2.1213, 3, -2.1213], look_at: [0, 0.2, 0]}
  - {time: 1.0, position: [3, 3, 0], look_at: [0, 0.2, 0]}
  - {time: 1.5, position: [2.1213, 3, 2.1213], look_at: [0, 0.2, 0]}
  - {time: 2.0, position: [0, 3, 3], look_at: [0, 0.2, 0]}
  - {time: 2.5, position: [-2.1213, 3, 2.1213], look_at: [0, 0.2, 0]}
  - {time: 3.0, position: [-3, 3, 0], look_at: [0, 0.2, 0]}
  - {time: 3.5, position: [-2.1213, 3, -2.1213], look_at: [0, 0.2, 0]}
  - {time: 4.0, position: [0, 3, -3], look_at: [0, 0.2, 0]}
