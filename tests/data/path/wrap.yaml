# Euler yaw 350 -> 10: euler sweeps 340 degrees, the quaternion modes turn 20 (a warning).
fps: 10
interpolation:
  orientation: euler
keys:
  - time: 0
    position: [0, 1, 0]
    euler: {order: YXZ, degrees: [350, 0, 0]}
  - time: 1
    position: [1, 1, 0]
    euler: {order: YXZ, degrees: [10, 0, 0]}
