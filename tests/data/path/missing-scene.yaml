# A path whose scene does not exist: sample and check warn, render refuses.
fps: 2
scene: no-such-scene.pov
keys:
  - time: 0
    position: [0, 1, -4]
    look_at: [0, 1, 0]
  - time: 1
    position: [1, 1, -4]
    look_at: [0, 1, 0]
