# compare_tiny.yaml: the gimbal keys (pitch 60 to pitch 120 over the top,
# the second key written canonically as YXZ (180, 60, 180)) at 4 fps and
# 32x24, for the `flypath compare` tests: 9 frames.
fps: 4
size: [32, 24]
scene: compare_tiny.pov
interpolation:
  orientation: squad
keys:
  - time: 0
    position: [0, 3.2, 0]
    euler: {order: YXZ, degrees: [0, 60, 0]}
  - time: 2
    position: [0, 3.2, 0]
    euler: {order: YXZ, degrees: [180, 60, 180]}
