# Golden test data for spline and tcb (issue 10): corner.yaml's pan and tilt
# with uneven key times (the pan in 0.5 s, the tilt in 1.5 s) and a tcb key
# that follows the arriving chord (bias 1) and widens (tension -0.5). The
# camera turns without moving, 4 m south of the axis markers.
fps: 24
size: [96, 72]
scene: ../../../scenes/gallery.pov
interpolation: {orientation: tcb}
keys:
  - time: 0
    position: [0, 1.7, -4]
    euler: {order: YXZ, degrees: [0, 0, 0]}
  - time: 0.5
    position: [0, 1.7, -4]
    euler: {order: YXZ, degrees: [60, 0, 0]}
    tension: -0.5
    bias: 1
  - time: 2
    position: [0, 1.7, -4]
    euler: {order: YXZ, degrees: [60, -50, 0]}
