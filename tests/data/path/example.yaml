# The issue's example (without a scene): every orientation form, uneven keys.
fps: 24                        # default 24
size: [320, 240]               # width, height; default 320x240
interpolation:
  orientation: squad           # squad | squad-timed | slerp | nlerp | euler | look-at
  position: catmull-rom        # catmull-rom | centripetal | linear
  speed: keyed                 # keyed | constant
  euler_order: YXZ
keys:
  - time: 0.0
    position: [0, 1.6, -8]
    look_at: [0, 1, 0]
    up: [0, 1, 0]
    fov: 60
  - time: 2.5
    position: [4, 2, -4]
    quaternion: [0.92, 0, 0.38, 0]
  - time: 5
    position: [6, 2, 0]
    euler: {order: YXZ, degrees: [90, -10, 0]}
  - time: 7
    position: [6, 3, 4]
    axis_angle: {axis: [0, 1, 0], degrees: 120}
