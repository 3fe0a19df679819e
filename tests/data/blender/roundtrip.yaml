# Round trips through Blender (tests/blender_export_test.cpp): a roll, a pitch past
# 60 degrees (to 75, then over the top), and a zoom, in 25 frames at 12 fps.
fps: 12
size: [160, 120]
keys:
  - time: 0
    position: [0, 1.6, -8]
    look_at: [0, 1, 0]
    fov: 60
  - time: 0.5
    position: [3, 2.5, -5]
    euler: {order: YXZ, degrees: [-30, -75, 40]}
    fov: 35
  - time: 1.25
    position: [4, 4, 1]
    euler: {order: YXZ, degrees: [60, -80, 100]}
    fov: 80
  - time: 2
    position: [-2, 1, 3]
    quaternion: [0.3, -0.5, 0.7, 0.4]
    fov: 50
