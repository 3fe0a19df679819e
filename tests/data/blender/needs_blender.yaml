# A path over a .blend (tests/cli_options.cmake: without Blender, render exits 4).
size: [64, 48]
scene: placeholder.blend
keys:
  - time: 0
    position: [0, 1, -8]
    look_at: [0, 1, 0]
  - time: 1
    position: [1, 1, -8]
    look_at: [0, 1, 0]
