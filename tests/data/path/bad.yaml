# Three errors: a typo, a bad enum value, a time going back.
fps: 24
interpolation:
  orientation: sqaud
keys:
  - time: 0
    position: [0, 0, 0]
    quaternion: [1, 0, 0, 0]
  - time: 1
    postion: [1, 0, 0]
    quaternion: [1, 0, 0, 0]
  - time: 0.5
    position: [2, 0, 0]
    quaternion: [1, 0, 0, 0]
