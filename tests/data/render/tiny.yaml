# Ten frames over tiny.pov for the render CLI tests (64x48: fast).
fps: 24
size: [64, 48]
scene: tiny.pov
keys:
  - frame: 0
    position: [0, 1, -6]
    look_at: [0, 0, 0]
  - frame: 3
    position: [3, 1.5, -5]
    look_at: [0, 0, 0]
  - frame: 6
    position: [5, 2, -2]
    look_at: [0, 0, 0]
  - frame: 9
    position: [6, 2, 1]
    look_at: [0, 0, 0]
