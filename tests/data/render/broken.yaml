# A path over a scene with a syntax error: every frame fails.
fps: 24
size: [64, 48]
scene: broken.pov
keys:
  - frame: 0
    position: [0, 1, -6]
    look_at: [0, 0, 0]
  - frame: 1
    position: [1, 1, -6]
    look_at: [0, 0, 0]
