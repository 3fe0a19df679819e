# Golden test data for camera shake (issue 23): a slow dolly towards the axis markers
# with a strong hand-held shake (3 degrees and 0.05 units RMS around 2 Hz, seed 5).
fps: 24
size: [96, 72]
scene: ../../../scenes/gallery.pov
interpolation: {orientation: squad}
shake: {rotation: 3, position: 0.05, frequency: 2, seed: 5}
keys:
  - {time: 0, position: [0, 1.7, -5], euler: {order: YXZ, degrees: [0, 0, 0]}}
  - {time: 2, position: [0, 1.7, -4], euler: {order: YXZ, degrees: [0, 0, 0]}}
