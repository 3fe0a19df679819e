# Keys on which the spline (scipy's RotationSpline) has no solution: the iteration for its
# angular rates diverges (to 1e170 rad/s in scipy 1.10), from turns of 100-160 degrees in
# 0.05 s beside segments of 1 s. Found by a generated corpus (issue 12's scale work).
fps: 12
size: [64, 48]
interpolation: {orientation: squad-timed, position: catmull-rom, speed: constant}
keys:
  - time: 0.0000
    position: [-2.3287, 0.5584, 1.7664]
    euler: {order: YXZ, degrees: [1.113, 63.728, -25.151]}
  - time: 1.0000
    position: [2.2819, 0.5082, 4.4622]
    axis_angle: {axis: [-0.155, 0.252, -0.897], degrees: -131.592}
  - time: 1.0500
    position: [2.7421, 1.1510, 2.4610]
    quaternion: [0.308799, -0.562474, -0.525602, 0.558577]
  - time: 1.1000
    position: [4.1138, 1.1896, -1.5834]
    quaternion: [0.620395, -0.432292, -0.424431, 0.498088]
  - time: 2.1000
    position: [-3.6086, 0.7102, 2.3623]
    quaternion: [0.177808, -0.764871, 0.407566, -0.466098]
  - time: 4.6000
    position: [-4.9175, 0.2505, 0.3977]
    quaternion: [0.999997, 0.000562, 0.000290, -0.002326]
    fov: 41.53
  - time: 5.6000
    position: [2.0085, 0.4361, 4.3972]
    axis_angle: {axis: [0.917, 0.149, 0.110], degrees: 38.084}
    fov: 46.10
  - time: 5.6500
    position: [-3.7866, 2.1164, 4.5092]
    quaternion: [0.527806, -0.009966, -0.478881, -0.701423]
  - time: 5.7000
    position: [3.6737, 0.3299, 3.8171]
    euler: {order: YXZ, degrees: [-19.480, -15.653, 29.164]}
