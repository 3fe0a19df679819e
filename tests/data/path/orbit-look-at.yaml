# Every key looks at the origin: check adds the look-at column.
fps: 12
interpolation: {orientation: look-at, speed: constant}
keys:
  - {time: 0, position: [0, 2, -8], look_at: [0, 0, 0]}
  - {time: 1, position: [8, 2, 0], look_at: [0, 0, 0]}
  - {time: 3, position: [0, 2, 8], look_at: [0, 0, 0], fov: 45}
  - {time: 4, position: [-8, 2, 0], look_at: [0, 0, 0]}
